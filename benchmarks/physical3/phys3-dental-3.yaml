id: phys3-dental-3
scene: scenes/dental_tray.yaml
instruction: put the blue rinse cup on the instrument tray
expect:
- all:
  - ['on', cup_blue, instrument_tray]
why: free corner of the tray (about 11 x 11 cm) behind the bur block takes the cup; nothing must move
category: tight
tags: [tight-place]
