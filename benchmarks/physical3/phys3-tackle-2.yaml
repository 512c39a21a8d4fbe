id: phys3-tackle-2
scene: scenes/tackle_table.yaml
instruction: stack the spools with the red one at the bottom, then the yellow one, and the green one on top
expect:
- all:
  - ['on', spool_yellow, spool_red]
  - ['on', spool_green, spool_yellow]
category: stack-ordered
