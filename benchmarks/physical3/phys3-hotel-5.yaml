id: phys3-hotel-5
scene: scenes/hotel_desk.yaml
instruction: take the fork from the tray and lay it next to the notepad
expect:
- all:
  - ['off', fork, room_service_tray]
  - [beside, fork, notepad]
category: tight
tags: [cutlery-2cm]
