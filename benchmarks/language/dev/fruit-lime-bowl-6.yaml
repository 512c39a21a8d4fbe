id: fruit-lime-bowl-6
category: single
tags: [fruit-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: can you put the lime in the bowl
expect:
- all:
  - ['on', lime, bowl]
