id: phys4-post-07
scene: scenes/post.yaml
instruction: 'put the wallet on the white parcel, then put the stamp roll on the wallet'
expect:
  - all: [['on', wallet, parcel_small]]
  - all: [['on', stamp_roll, wallet]]
category: stack
tags: [stack, sequential, thin]
