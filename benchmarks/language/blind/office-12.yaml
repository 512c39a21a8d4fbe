id: office-12
scene: scenes/home_office.yaml
category: verb
instruction: "keep the water bottle away from the laptop pls"
expect:
  - all: [[far_from, water_bottle, laptop]]
tags: [far]
