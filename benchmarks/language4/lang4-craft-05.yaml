id: lang4-craft-05
scene: scenes/craft_table.yaml
instruction: "put the pom pom on the paper"
expect: []
expect_refusal: true
why: "two pom poms (a small one on the tray, a big one in the bowl) and nothing in the sentence says which"
category: refusal
tags: [ambiguous]
