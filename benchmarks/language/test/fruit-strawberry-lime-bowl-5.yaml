id: fruit-strawberry-lime-bowl-5
category: multiple
tags: [fruit-strawberry-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: I want the strawberry and the lime inside the bowl
expect:
- all:
  - ['on', strawberry, bowl]
  - ['on', lime, bowl]
