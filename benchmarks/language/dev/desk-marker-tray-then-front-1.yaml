id: desk-marker-tray-then-front-1
category: sequential
tags: [desk-marker-tray-then-front]
scene: ../scenes/desk.yaml
instruction: put the marker on the tray, then move it in front of the tray
expect:
- all:
  - ['on', marker, tray]
- all:
  - [in_front_of, marker, tray]
