id: p2-office-green-marker-stapler
scene: scenes/office_supply_shelf.yaml
category: tight
instruction: "put the green marker next to the stapler"
expect:
  - all: [[beside, marker_green, stapler]]
why: "the green marker lies between the blue and the black marker, 2.5 cm from each"
tags: ["markers", "close-neighbours", "middle"]
