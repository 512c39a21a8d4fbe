id: desk-marker-tray-then-front-6
category: sequential
tags: [desk-marker-tray-then-front]
scene: ../scenes/desk.yaml
instruction: marker onto the tray, then in front of the tray
expect:
- all:
  - ['on', marker, tray]
- all:
  - [in_front_of, marker, tray]
