id: phys4-jeweller-07
scene: scenes/jeweller.yaml
instruction: put the ring mandrel on the tray
expect:
  - all: [['on', ring_mandrel, ring_tray]]
why: '300 mm polished steel rod, friction 0.25, longer than the tray: must be gripped at its middle'
category: support
tags: [slippery, long, support]
