id: lang3-labbench-02
scene: scenes/lab_bench.yaml
instruction: pleaase move the middle beaker behind the big one
expect:
- all: [[behind, beaker_2, beaker_3]]
category: position
tags: [middle, typo, comparative]
