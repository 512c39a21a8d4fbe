id: breakfast-jar-behind-spoon-1
category: single
tags: [breakfast-jar-behind-spoon]
scene: ../scenes/breakfast.yaml
instruction: the jam jar goes behind the spoon
expect:
- all:
  - [behind, jar, spoon]
