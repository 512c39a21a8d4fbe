id: desk-marker-tray-then-front-7
category: sequential
tags: [desk-marker-tray-then-front]
scene: ../scenes/desk.yaml
instruction: put the marker on the tray. afterwards, move it to the front of the tray
expect:
- all:
  - ['on', marker, tray]
- all:
  - [in_front_of, marker, tray]
