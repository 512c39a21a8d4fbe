id: pref4-art-04
scene: scenes/art_c1.yaml
memory:
  - scenes/art_paintday.yaml
  - scenes/art_tidy.yaml
today: 2025-05-21
instruction: "put it back like yesterday"
expect: []
expect_refusal: true
why: "today is 21 May; the remembered arrangements are from 16 and 19 May, none from yesterday (20 May)"
category: preference
tags: [refusal, no-such-memory, dated-memory, yesterday]
