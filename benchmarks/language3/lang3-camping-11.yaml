id: lang3-camping-11
scene: scenes/camping.yaml
instruction: swap the lantern and the gas canister
expect:
- all: [[right_of, canister, lantern]]
why: canister starts left-back of the lantern; swapped it is right of it
category: swap
tags: [swap]
