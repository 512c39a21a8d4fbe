id: garden-onion-garlic-together-4
category: multiple
tags: [garden-onion-garlic-together]
scene: ../scenes/garden.yaml
instruction: I want the onion and garlic together
expect:
- all:
  - [together, onion, garlic]
