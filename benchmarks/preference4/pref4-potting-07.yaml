id: pref4-potting-07
scene: scenes/potting_c1.yaml
memory:
  - scenes/potting_sowing.yaml
  - scenes/potting_base.yaml
today: 2025-04-14
instruction: "just the pruners and the gloves"
expect:
  - all: [[right_of, pruners, caddy], ["off", pruners, seed_packet_1], ["on", gloves, soil_bag]]
category: preference
tags: [partial, terse, on-top-of-other]
