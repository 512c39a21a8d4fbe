id: breakfast-jar-behind-spoon-3
category: single
tags: [breakfast-jar-behind-spoon]
scene: ../scenes/breakfast.yaml
instruction: the jar should be behind the spoon
expect:
- all:
  - [behind, jar, spoon]
