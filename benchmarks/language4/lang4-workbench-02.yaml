id: lang4-workbench-02
scene: scenes/garage_workbench.yaml
instruction: "put the jar next to the drill on the rag"
expect:
  - all: [["on", "jar_1", "rag"]]
why: "two identical jars; only the one behind the screwdriver is next to the drill (the drill is not on the rag, so the other reading does not apply)"
category: reference
tags: [relation-reference, thin-support]
