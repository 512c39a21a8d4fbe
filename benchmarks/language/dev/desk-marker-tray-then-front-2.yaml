id: desk-marker-tray-then-front-2
category: sequential
tags: [desk-marker-tray-then-front]
scene: ../scenes/desk.yaml
instruction: first put the red marker onto the tray, then put it in front of the tray
expect:
- all:
  - ['on', marker, tray]
- all:
  - [in_front_of, marker, tray]
