id: fruit-lime-bowl-5
category: single
tags: [fruit-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: put the little green fruit in the bowl
expect:
- all:
  - ['on', lime, bowl]
