# today Monday 14 April: Saturday = 12 April (the 5th was a Saturday too, but "on Saturday" is the last one).
# The trowel is missing; the phone stays.
id: pref4-potting-10
scene: scenes/potting_c2.yaml
memory:
  - scenes/potting_sowing.yaml
  - scenes/potting_base.yaml
today: 2025-04-14
instruction: "Hi! Could you put the bench back like it was on Saturday? My phone can stay where it is, thanks"
expect:
  - all: [[right_of, twine, seed_packet_2], [behind, twine, plant_labels], ["off", twine, caddy], ["on", hand_fork, caddy]]
category: preference
tags: [dated-memory, weekday, polite, missing-object, no-rule-left, judgment-call]
