id: fruit-lime-bowl-2
category: single
tags: [fruit-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: the lime belongs in the bowl
expect:
- all:
  - ['on', lime, bowl]
