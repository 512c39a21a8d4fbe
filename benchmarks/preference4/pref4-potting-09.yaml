# "fork" = the hand fork.
id: pref4-potting-09
scene: scenes/potting_c2.yaml
memory:
  - scenes/potting_sowing.yaml
  - scenes/potting_base.yaml
today: 2025-04-14
instruction: "put the twine n the fork back were they go"
expect:
  - all: [[right_of, twine, seed_packet_2], [behind, twine, plant_labels], ["off", twine, caddy], ["on", hand_fork, caddy]]
category: preference
tags: [partial, typo, synonym, where-it-belongs]
