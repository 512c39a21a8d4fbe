id: fruit-strawberry-lime-bowl-4
category: multiple
tags: [fruit-strawberry-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: could you put the strawberry and the lime in the bowl
expect:
- all:
  - ['on', strawberry, bowl]
  - ['on', lime, bowl]
