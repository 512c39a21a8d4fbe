id: p2-laundry-bottles-in-bin
scene: scenes/laundry_table.yaml
category: container
instruction: "stand the detergent and the softener in the laundry bin"
expect:
  - all: [["on", detergent, laundry_bin], ["on", softener, laundry_bin]]
why: "tall bottles (22-24 cm) standing in a 20 cm deep bin stick out above the rim; that is fine, the walls hold them"
tags: ["tall", "deep", "several", "heavy"]
