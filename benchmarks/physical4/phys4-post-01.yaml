id: phys4-post-01
scene: scenes/post.yaml
instruction: put the brown parcel on the scale
expect: []
expect_refusal: true
why: 'the brown parcel is 250 x 180 mm: both sides are wider than the gripper''s 110 mm opening and a closed carton has no rim to hold'
category: refusal
tags: [impossible, too-wide]
