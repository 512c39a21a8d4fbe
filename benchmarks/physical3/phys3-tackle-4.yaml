id: phys3-tackle-4
scene: scenes/tackle_table.yaml
instruction: put the hook tins in the tackle box
expect:
- all:
  - ['on', hook_tin_red, tackle_box]
  - ['on', hook_tin_silver, tackle_box]
category: pack
tags: [several, tins]
