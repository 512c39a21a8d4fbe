# "seed sowing" (5 April, older memory): pots in a row in front of the seed packets; the new pot joins
# the row.
id: pref4-potting-06
scene: scenes/potting_c1.yaml
memory:
  - scenes/potting_sowing.yaml
  - scenes/potting_base.yaml
today: 2025-04-14
instruction: "set the bench up for seed sowing again"
expect:
  - all: [[together, pot_1, pot_2, pot_3], [in_front_of, pot_1, seed_packet_1], [in_front_of, pot_2, seed_packet_2], [near, pot_4, pot_3], ["off", pot_4, seed_packet_2], [right_of, twine, seed_packet_2], [right_of, pruners, caddy], ["off", pruners, seed_packet_1], ["on", gloves, soil_bag]]
category: preference
tags: [named-memory, older-memory, unseen-same-label, no-rule-left, judgment-call]
