id: fruit-lime-bowl-1
category: single
tags: [fruit-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: pop the lime into the bowl
expect:
- all:
  - ['on', lime, bowl]
