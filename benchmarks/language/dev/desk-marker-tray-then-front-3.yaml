id: desk-marker-tray-then-front-3
category: sequential
tags: [desk-marker-tray-then-front]
scene: ../scenes/desk.yaml
instruction: place the marker on the tray and after that move it in front of the tray
expect:
- all:
  - ['on', marker, tray]
- all:
  - [in_front_of, marker, tray]
