id: fruit-lime-bowl-3
category: single
tags: [fruit-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: could you drop the lime in the fruit bowl
expect:
- all:
  - ['on', lime, bowl]
