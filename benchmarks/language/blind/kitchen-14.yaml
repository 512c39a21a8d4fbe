id: kitchen-14
scene: scenes/kitchen_after_shopping.yaml
category: pronoun
instruction: "put one red apple in the bowl and the other next to the green one"
expect:
  - any:
      - [["on", apple_1, fruit_bowl], [beside, apple_2, apple_3]]
      - [["on", apple_2, fruit_bowl], [beside, apple_1, apple_3]]
why: "either red apple may go in the bowl; the remaining red one ends next to the green apple"
tags: [one-anaphora]
