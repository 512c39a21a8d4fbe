id: office-03
scene: scenes/home_office.yaml
category: colour
instruction: "Could you move the white mug next to the black one?"
expect:
  - all: [[beside, mug_1, mug_2]]
tags: [polite, one-anaphora]
