# the new pot joins the row of pots; the marker pen has no rule and stays.
id: pref4-potting-01
scene: scenes/potting_c1.yaml
memory:
  - scenes/potting_sowing.yaml
  - scenes/potting_base.yaml
today: 2025-04-14
instruction: "tidy up the bench"
expect:
  - all: [[together, pot], [behind, pot_1, seed_packet_1], [near, pot_4, pot_3], ["off", pot_4, seed_packet_2], [right_of, pruners, caddy], ["off", pruners, seed_packet_1], ["on", gloves, soil_bag]]
category: preference
tags: [tidy, newest-memory, unseen-same-label, no-rule-left, on-top-of-other]
