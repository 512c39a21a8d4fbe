name: potting_bench
workspace: {size: [0.80, 0.55]}
objects:
  - {id: seed_tray, label: seed tray, shape: box, size: [0.35, 0.22, 0.06], pose: [-0.20, 0.14, 0], support: true, container: true, wall: 0.004, color: [0.1, 0.1, 0.1], mass: 0.2}
  - {id: big_pot, label: pot, shape: cylinder, size: [0.18, 0.18, 0.16], pose: [0.09, 0.16, 0], support: true, container: true, wall: 0.008, color: [0.8, 0.45, 0.3], mass: 0.9}
  - {id: small_pot, label: pot, shape: cylinder, size: [0.11, 0.11, 0.10], pose: [-0.30, -0.12, 0], support: true, container: true, wall: 0.006, color: [0.8, 0.45, 0.3], mass: 0.35}
  - {id: square_planter, label: planter, shape: box, size: [0.20, 0.20, 0.15], pose: [0.29, 0.16, 0], support: true, container: true, wall: 0.008, color: [0.5, 0.5, 0.5], mass: 0.8}
  - {id: seed_box, label: seed box, shape: box, size: [0.15, 0.06, 0.08], pose: [0.295, 0.027, 0], color: [0.9, 0.7, 0.2], mass: 0.15}
  - {id: seedling_pot_1, label: seedling pot, shape: box, size: [0.07, 0.07, 0.07], pose: [-0.15, -0.05, 0], support: true, container: true, wall: 0.002, color: [0.1, 0.1, 0.1], mass: 0.1}
  - {id: seedling_pot_2, label: seedling pot, shape: box, size: [0.07, 0.07, 0.07], pose: [-0.07, -0.05, 0], support: true, container: true, wall: 0.002, color: [0.1, 0.1, 0.1], mass: 0.1}
  - {id: seedling_pot_3, label: seedling pot, shape: box, size: [0.07, 0.07, 0.07], pose: [0.01, -0.05, 0], support: true, container: true, wall: 0.002, color: [0.1, 0.1, 0.1], mass: 0.1}
  - {id: seed_packet, label: seed packet, shape: box, size: [0.09, 0.14, 0.002], pose: [0.10, -0.15, 0], support: true, color: [0.9, 0.3, 0.5], mass: 0.01}
  - {id: twine_ball, label: ball of twine, shape: ellipsoid, size: [0.09, 0.09, 0.09], pose: [0.10, -0.02, 0], color: [0.3, 0.6, 0.2], mass: 0.1}
  - {id: trowel, label: trowel, shape: box, size: [0.28, 0.07, 0.03], pose: [-0.17, -0.23, 0], color: [0.6, 0.6, 0.6], mass: 0.2}
  - {id: gloves, label: gloves, shape: box, size: [0.22, 0.10, 0.02], pose: [0.28, -0.18, 0], color: [0.2, 0.6, 0.2], mass: 0.08}
  - {id: plant_labels, label: plant labels, shape: box, size: [0.12, 0.02, 0.01], pose: [-0.05, -0.14, 0], color: [1.0, 1.0, 1.0], mass: 0.02}
