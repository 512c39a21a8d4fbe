id: lang2-sewing-10
scene: scenes/sewing_corner.yaml
instruction: "I'm forever losing yarn under the sofa, the cat gets it, so let's have all the yarn in the knitting basket, please."
expect:
  - all: [["on", yarn_ball_1, basket], ["on", yarn_ball_2, basket], ["on", yarn_ball_3, basket]]
category: category
why: "the cream ball is already in the basket and must stay there"
tags: [rambler, sewing_corner]
