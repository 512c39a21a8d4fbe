# the compact (in its everyday place now) moves to the night-out kit.
id: pref4-vanity-02
scene: scenes/vanity_c1.yaml
memory:
  - scenes/vanity_everyday.yaml
  - scenes/vanity_nightout.yaml
  - scenes/vanity_0409.yaml
today: 2025-04-10
instruction: "make it look like it did for the night out"
expect:
  - all: [[together, perfume_2, lipstick_1, compact], [left_of, compact, palette], ["on", lipstick_3, organizer], ["on", lipstick_4, organizer], ["on", ring, ring_dish], [in_front_of, nail_polish_1, organizer], [in_front_of, nail_polish_2, organizer], [together, nail_polish_1, nail_polish_2]]
category: preference
tags: [named-memory, older-memory, unseen-same-label, no-rule-left]
