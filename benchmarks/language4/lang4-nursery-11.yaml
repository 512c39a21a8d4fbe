id: lang4-nursery-11
scene: scenes/nursery_changing_table.yaml
instruction: "Please you can put the bottle next to the wipes?"
expect:
  - all: [["beside", "baby_bottle", "wipes"]]
category: placement
tags: [non-native, polite]
