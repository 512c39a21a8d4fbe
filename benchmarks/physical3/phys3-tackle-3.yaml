id: phys3-tackle-3
scene: scenes/tackle_table.yaml
instruction: stack the spools
expect:
- any:
  - - ['on', spool_yellow, spool_red]
    - ['on', spool_green, spool_yellow]
  - - ['on', spool_green, spool_red]
    - ['on', spool_yellow, spool_green]
  - - ['on', spool_red, spool_yellow]
    - ['on', spool_green, spool_red]
  - - ['on', spool_green, spool_yellow]
    - ['on', spool_red, spool_green]
  - - ['on', spool_red, spool_green]
    - ['on', spool_yellow, spool_red]
  - - ['on', spool_yellow, spool_green]
    - ['on', spool_red, spool_yellow]
category: stack-free
tags: [no-order]
