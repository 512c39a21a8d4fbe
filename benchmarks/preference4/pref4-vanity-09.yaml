id: pref4-vanity-09
scene: scenes/vanity_c1.yaml
memory:
  - scenes/vanity_everyday.yaml
  - scenes/vanity_nightout.yaml
  - scenes/vanity_0409.yaml
today: 2025-04-10
instruction: "put everything back, and put my phone behind the compact"
expect:
  - all: [["on", lipstick_1, organizer], ["on", lipstick_3, organizer], ["on", lipstick_4, organizer], ["on", ring, ring_dish], ["on", perfume_2, perfume_tray], [in_front_of, nail_polish_1, compact], [together, nail_polish_1, nail_polish_2], [behind, phone, compact]]
category: preference
tags: [restore-all, mixed-explicit, no-rule-given-place, unseen-same-label]
