id: fruit-lime-bowl-7
category: single
tags: [fruit-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: the lime should end up in the bowl
expect:
- all:
  - ['on', lime, bowl]
