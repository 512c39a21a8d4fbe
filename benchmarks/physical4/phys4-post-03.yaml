id: phys4-post-03
scene: scenes/post.yaml
instruction: put the white parcel on the scale
expect:
  - all: [['on', parcel_small, scale]]
why: '100 mm wide, 0.6 kg: gripped across its narrow side, close to the 110 mm limit'
category: support
tags: [near-limit, support]
