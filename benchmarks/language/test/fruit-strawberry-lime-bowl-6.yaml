id: fruit-strawberry-lime-bowl-6
category: multiple
tags: [fruit-strawberry-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: the strawberry and the lime belong in the bowl
expect:
- all:
  - ['on', strawberry, bowl]
  - ['on', lime, bowl]
