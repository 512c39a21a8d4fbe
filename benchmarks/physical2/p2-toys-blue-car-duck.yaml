id: p2-toys-blue-car-duck
scene: scenes/toddler_toy_table.yaml
category: tight
instruction: "park the blue car next to the duck"
expect:
  - all: [[beside, car_blue, duck]]
why: "the blue car is parked between the red and the green car, 2.5 cm from each"
tags: ["close-neighbours", "middle"]
