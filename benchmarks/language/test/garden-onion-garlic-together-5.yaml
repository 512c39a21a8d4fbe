id: garden-onion-garlic-together-5
category: multiple
tags: [garden-onion-garlic-together]
scene: ../scenes/garden.yaml
instruction: bring the onion and the garlic close together
expect:
- all:
  - [together, onion, garlic]
