id: fruit-strawberry-lime-bowl-3
category: multiple
tags: [fruit-strawberry-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: drop the strawberry into the bowl and the lime also
expect:
- all:
  - ['on', strawberry, bowl]
  - ['on', lime, bowl]
