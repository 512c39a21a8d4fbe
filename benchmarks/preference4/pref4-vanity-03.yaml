# UNSURE: the lip gloss never appeared; it is expected to join the lipsticks (same kind of thing,
# like a new orange going where the apples went). Hair clip: no rule, stays. Foundation missing.
id: pref4-vanity-03
scene: scenes/vanity_c2.yaml
memory:
  - scenes/vanity_everyday.yaml
  - scenes/vanity_nightout.yaml
  - scenes/vanity_0409.yaml
today: 2025-04-10
instruction: "like everyday please"
expect:
  - all: [["on", lipstick_1, organizer], [right_of, compact, ring_dish], ["on", perfume_2, perfume_tray], ["on", lip_gloss, organizer]]
category: preference
tags: [named-memory, unseen-category, missing-object, no-rule-left, polite, unsure]
