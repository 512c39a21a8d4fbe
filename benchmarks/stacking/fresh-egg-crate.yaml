id: fresh-egg-crate
category: container
scene: scenes/pantry_shelf.yaml
instruction: could you put the egg into the crate
tags: [fresh, container]
expect:
- all:
  - ['on', egg, crate]
