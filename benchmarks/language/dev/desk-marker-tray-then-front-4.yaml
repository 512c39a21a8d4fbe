id: desk-marker-tray-then-front-4
category: sequential
tags: [desk-marker-tray-then-front]
scene: ../scenes/desk.yaml
instruction: put the marker in the tray; once that's done, move it in front of it
expect:
- all:
  - ['on', marker, tray]
- all:
  - [in_front_of, marker, tray]
