id: pref4-minis-03
scene: scenes/minis_c2.yaml
memory:
  - scenes/minis_batch.yaml
  - scenes/minis_base.yaml
today: 2025-07-14
instruction: "put the brush back"
expect: []
expect_refusal: true
why: "two brushes are out of place (red brush_1 at the front, green brush_2 on the palette): \"the brush\" is ambiguous, name both"
category: preference
tags: [refusal, ambiguous, singular-reference, terse]
