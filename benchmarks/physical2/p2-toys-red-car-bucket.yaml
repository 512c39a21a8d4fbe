id: p2-toys-red-car-bucket
scene: scenes/toddler_toy_table.yaml
category: tight
instruction: "put the red car in the bucket"
expect:
  - all: [["on", car_red, toy_bucket]]
why: "the red car is at the end of the row, 2.5 cm from the blue car"
tags: ["close-neighbours", "container"]
