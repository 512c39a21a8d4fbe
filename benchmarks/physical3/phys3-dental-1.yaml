id: phys3-dental-1
scene: scenes/dental_tray.yaml
instruction: put the probe in the kidney dish
expect:
- all:
  - ['on', probe, kidney_dish]
why: 'probe lies between mirror and tweezers about 2.5 cm apart: reachable without moving them'
category: tight
tags: [instruments-2cm]
