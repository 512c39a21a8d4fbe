id: phys3-hotel-2
scene: scenes/hotel_desk.yaml
instruction: take the phone off the notepad
expect:
- all:
  - ['off', phone, notepad]
category: flat
tags: ['off', 8mm]
