id: kids-19
scene: scenes/kids_play_table.yaml
category: refusal
instruction: "put the dinosaur in the toy box please"
expect: []
expect_refusal: true
why: "there is no dinosaur on the table"
tags: [missing-object]
