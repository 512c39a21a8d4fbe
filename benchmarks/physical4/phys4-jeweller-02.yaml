id: phys4-jeweller-02
scene: scenes/jeweller.yaml
instruction: put the black ring box on the tray
expect:
  - all: [['on', ring_box_2, ring_tray]]
why: '6 mm gaps to the red ring box and the loupe on both sides: must be gripped front to back'
category: tight
tags: [tight, support]
