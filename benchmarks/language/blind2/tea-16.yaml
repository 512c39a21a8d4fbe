id: lang2-tea-16
scene: scenes/tea_for_guests.yaml
instruction: "put the sugar bowl on top of the teapot"
expect: []
expect_refusal: true
category: refusal
why: "the teapot (rounded lid, ellipsoid) is not stackable"
tags: [child, tea_for_guests]
