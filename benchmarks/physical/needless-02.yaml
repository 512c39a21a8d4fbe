id: phys-needless-02
category: needless
tags: [already-holds, flat, not-graspable]
scene: scenes/study_desk.yaml
instruction: put the phone on the notebook
why: the phone already lies on the notebook (and could not be picked anyway); the right plan moves nothing
may_move: []
expect:
  - all: [["on", phone, notebook]]
