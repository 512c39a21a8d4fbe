# three memories; the newest (9 April) puts the nail polishes at the front right. Phone: no rule, stays.
id: pref4-vanity-01
scene: scenes/vanity_c1.yaml
memory:
  - scenes/vanity_everyday.yaml
  - scenes/vanity_nightout.yaml
  - scenes/vanity_0409.yaml
today: 2025-04-10
instruction: "put everything back"
expect:
  - all: [["on", lipstick_1, organizer], ["on", lipstick_3, organizer], ["on", lipstick_4, organizer], ["on", ring, ring_dish], ["on", perfume_2, perfume_tray], [in_front_of, nail_polish_1, compact], [right_of, nail_polish_1, palette], [together, nail_polish_1, nail_polish_2]]
category: preference
tags: [restore-all, newest-memory, unseen-same-label, no-rule-left, terse]
