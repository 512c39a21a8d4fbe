id: p2-office-glue-pencup
scene: scenes/office_supply_shelf.yaml
category: container
instruction: "put the glue stick in the pen cup with the pens"
expect:
  - all: [["on", glue_stick, pen_cup]]
why: "the pen cup already holds two standing pens; the 2.5 cm glue stick still fits beside them (round in round)"
tags: ["already-holds", "round-in-round", "standing"]
