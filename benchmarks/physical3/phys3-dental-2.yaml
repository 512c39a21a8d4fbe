id: phys3-dental-2
scene: scenes/dental_tray.yaml
instruction: move the tweezers and the probe into the kidney dish
expect:
- all:
  - ['on', tweezers, kidney_dish]
  - ['on', probe, kidney_dish]
category: pack
tags: [instruments-2cm, oval]
