name: dental_tray
workspace: {size: [0.70, 0.50]}
objects:
  - {id: instrument_tray, label: instrument tray, shape: box, size: [0.28, 0.18, 0.012], pose: [-0.15, 0.10, 0], support: true, container: true, wall: 0.003, color: [0.8, 0.8, 0.82], mass: 0.3}
  - {id: mirror, label: mirror, shape: box, size: [0.16, 0.022, 0.01], pose: [-0.25, 0.10, 90], z: 0.003, "on": instrument_tray, color: [0.8, 0.8, 0.82], mass: 0.02}
  - {id: probe, label: probe, shape: box, size: [0.16, 0.012, 0.008], pose: [-0.21, 0.10, 90], z: 0.003, "on": instrument_tray, color: [0.8, 0.8, 0.82], mass: 0.02}
  - {id: tweezers, label: tweezers, shape: box, size: [0.15, 0.015, 0.01], pose: [-0.17, 0.10, 90], z: 0.003, "on": instrument_tray, color: [0.8, 0.8, 0.82], mass: 0.02}
  - {id: excavator, label: excavator, shape: box, size: [0.16, 0.012, 0.008], pose: [-0.13, 0.10, 90], z: 0.003, "on": instrument_tray, color: [0.8, 0.8, 0.82], mass: 0.02}
  - {id: bur_block, label: bur block, shape: box, size: [0.06, 0.04, 0.02], pose: [-0.06, 0.05, 0], z: 0.003, "on": instrument_tray, color: [0.3, 0.5, 0.9], mass: 0.04}
  - {id: kidney_dish, label: kidney dish, shape: cylinder, size: [0.25, 0.12, 0.04], pose: [0.16, 0.16, 0], support: true, container: true, wall: 0.003, color: [0.8, 0.8, 0.82], mass: 0.15}
  - {id: cup_blue, label: rinse cup, shape: cylinder, size: [0.07, 0.07, 0.09], pose: [0.03, -0.02, 0], support: true, container: true, wall: 0.002, color: [0.3, 0.6, 1.0], mass: 0.01}
  - {id: cup_white, label: rinse cup, shape: cylinder, size: [0.07, 0.07, 0.09], pose: [0.12, -0.02, 0], support: true, container: true, wall: 0.002, color: [1.0, 1.0, 1.0], mass: 0.01}
  - {id: glove_box, label: glove box, shape: box, size: [0.25, 0.125, 0.09], pose: [-0.18, -0.15, 0], color: [0.5, 0.4, 0.8], mass: 0.5}
  - {id: cotton_box, label: cotton roll box, shape: box, size: [0.10, 0.06, 0.05], pose: [0.06, -0.17, 0], color: [1.0, 1.0, 1.0], mass: 0.05}
  - {id: mouthwash, label: mouthwash bottle, shape: cylinder, size: [0.06, 0.06, 0.16], pose: [0.27, -0.12, 0], color: [0.2, 0.7, 0.5], mass: 0.3}
