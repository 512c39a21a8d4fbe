id: pref4-potting-08
scene: scenes/potting_c1.yaml
memory:
  - scenes/potting_sowing.yaml
  - scenes/potting_base.yaml
today: 2025-04-14
instruction: "put everything back, and put the marker pen behind the pruners"
expect:
  - all: [[together, pot], [behind, pot_1, seed_packet_1], [near, pot_4, pot_3], ["off", pot_4, seed_packet_2], [right_of, pruners, caddy], ["off", pruners, seed_packet_1], ["on", gloves, soil_bag], [behind, marker_pen, pruners]]
category: preference
tags: [restore-all, mixed-explicit, no-rule-given-place, unseen-same-label]
