id: p2-cafe-basket-front-of-jar
scene: scenes/cafe_counter.yaml
category: container
instruction: "move the bread basket in front of the tip jar"
expect:
  - all: [[in_front_of, bread_basket, tip_jar]]
why: "the basket (25 x 16 cm) is wider than the 110 mm gripper and is picked by its rim; the only free band for it lies between the tray and the bowl"
tags: ["wide-container", "rim-grasp", "free-space"]
