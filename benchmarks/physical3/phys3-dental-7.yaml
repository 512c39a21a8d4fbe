id: phys3-dental-7
scene: scenes/dental_tray.yaml
instruction: stand the mouthwash bottle in the blue rinse cup
expect:
- all:
  - ['on', mouthwash, cup_blue]
why: 6 cm bottle in a 7 cm cup fits only as round in round; 16 cm bottle stands in a 9 cm cup
category: tall-in
tags: [round-in-round]
