id: phys3-dental-5
scene: scenes/dental_tray.yaml
instruction: take the bur block off the tray and put it beside the cotton roll box
expect:
- all:
  - ['off', bur_block, instrument_tray]
  - [beside, bur_block, cotton_box]
category: flat
tags: ['off', 2cm-thick]
