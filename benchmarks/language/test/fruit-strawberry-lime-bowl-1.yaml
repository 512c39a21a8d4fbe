id: fruit-strawberry-lime-bowl-1
category: multiple
tags: [fruit-strawberry-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: put the strawberry in the bowl and the lime too
expect:
- all:
  - ['on', strawberry, bowl]
  - ['on', lime, bowl]
