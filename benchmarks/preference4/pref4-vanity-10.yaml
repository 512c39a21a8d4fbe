# "the way I have them every day" = the arrangement named "everyday", not the newest one.
id: pref4-vanity-10
scene: scenes/vanity_c1.yaml
memory:
  - scenes/vanity_everyday.yaml
  - scenes/vanity_nightout.yaml
  - scenes/vanity_0409.yaml
today: 2025-04-10
instruction: "ugh I was in such a rush this morning, sorry - can you put my things back the way I have them every day? the phone can stay wherever it is"
expect:
  - all: [["on", lipstick_1, organizer], ["on", lipstick_3, organizer], ["on", lipstick_4, organizer], ["on", ring, ring_dish], ["on", perfume_2, perfume_tray], [in_front_of, nail_polish_1, organizer], [in_front_of, nail_polish_2, organizer], [together, nail_polish_1, nail_polish_2]]
category: preference
tags: [named-memory, rambling, unseen-same-label, no-rule-left, judgment-call]
