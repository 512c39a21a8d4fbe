id: pref4-potting-02
scene: scenes/potting_c1.yaml
memory:
  - scenes/potting_sowing.yaml
  - scenes/potting_base.yaml
today: 2025-04-14
instruction: "put the pots back"
expect:
  - all: [[together, pot], [behind, pot_1, seed_packet_1], [near, pot_4, pot_3], ["off", pot_4, seed_packet_2]]
category: preference
tags: [put-away-category, unseen-same-label, label-argument, terse]
