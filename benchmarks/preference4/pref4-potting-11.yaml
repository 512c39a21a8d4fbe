id: pref4-potting-11
scene: scenes/potting_c1.yaml
memory:
  - scenes/potting_sowing.yaml
  - scenes/potting_base.yaml
today: 2025-04-14
instruction: "pruners back please"
expect:
  - all: [[right_of, pruners, caddy], ["off", pruners, seed_packet_1]]
category: preference
tags: [where-it-belongs, single, on-top-of-other, polite]
