id: fruit-lime-bowl-4
category: single
tags: [fruit-lime-bowl]
scene: ../scenes/fruit.yaml
instruction: I want the lime inside the bowl please
expect:
- all:
  - ['on', lime, bowl]
