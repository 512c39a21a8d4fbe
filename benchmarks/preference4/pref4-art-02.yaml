id: pref4-art-02
scene: scenes/art_c1.yaml
memory:
  - scenes/art_paintday.yaml
  - scenes/art_tidy.yaml
today: 2025-05-21
instruction: "Can you put the crayons away please?"
expect:
  - all: [["on", crayon, crayon_box]]
category: preference
tags: [put-away-category, unseen-same-label, label-argument, polite]
