id: phys3-hotel-6
scene: scenes/hotel_desk.yaml
instruction: put the right coaster on the tray
expect:
- all:
  - ['on', coaster_2, room_service_tray]
why: 6 mm coaster; the only free spot on the tray is 11 x 11 cm at its front right
category: flat
tags: [coaster-on-tray, tight-place]
