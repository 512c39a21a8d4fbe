id: fruit-strawberry-lime-bowl-2
category: multiple
tags: [fruit-strawberry-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: the strawberry goes in the bowl, and the lime as well
expect:
- all:
  - ['on', strawberry, bowl]
  - ['on', lime, bowl]
