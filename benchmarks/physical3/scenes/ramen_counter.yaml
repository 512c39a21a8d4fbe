name: ramen_counter
workspace: {size: [0.70, 0.50]}
objects:
  - {id: serving_tray, label: tray, shape: box, size: [0.34, 0.26, 0.02], pose: [-0.17, 0.115, 0], support: true, container: true, wall: 0.006, color: [0.7, 0.1, 0.1], mass: 0.5}
  - {id: chopsticks_1, label: chopsticks, shape: box, size: [0.23, 0.02, 0.012], pose: [-0.17, 0.21, 0], z: 0.006, "on": serving_tray, color: [0.55, 0.35, 0.2], mass: 0.02}
  - {id: chopsticks_2, label: chopsticks, shape: box, size: [0.23, 0.02, 0.012], pose: [-0.17, 0.165, 0], z: 0.006, "on": serving_tray, color: [0.55, 0.35, 0.2], mass: 0.02}
  - {id: soup_spoon, label: soup spoon, shape: box, size: [0.14, 0.045, 0.035], pose: [-0.17, 0.11, 0], z: 0.006, "on": serving_tray, color: [1.0, 1.0, 1.0], mass: 0.04}
  - {id: bowl_big, label: bowl, shape: cylinder, size: [0.18, 0.18, 0.085], pose: [0.12, 0.15, 0], support: true, container: true, wall: 0.006, color: [0.1, 0.1, 0.1], mass: 0.45}
  - {id: bowl_medium, label: bowl, shape: cylinder, size: [0.145, 0.145, 0.07], pose: [0.10, -0.08, 0], support: true, container: true, wall: 0.005, color: [1.0, 1.0, 1.0], mass: 0.3}
  - {id: bowl_small, label: bowl, shape: cylinder, size: [0.12, 0.12, 0.06], pose: [0.27, -0.08, 0], support: true, container: true, wall: 0.005, color: [0.2, 0.3, 0.7], mass: 0.2}
  - {id: tea_cup, label: tea cup, shape: cylinder, size: [0.065, 0.065, 0.06], pose: [0.28, 0.17, 0], support: true, container: true, wall: 0.003, color: [0.4, 0.6, 0.3], mass: 0.1}
  - {id: sauce_dish, label: sauce dish, shape: cylinder, size: [0.09, 0.09, 0.02], pose: [0.28, 0.06, 0], support: true, container: true, wall: 0.003, color: [1.0, 1.0, 1.0], mass: 0.06}
  - {id: napkin_box, label: napkin box, shape: box, size: [0.24, 0.12, 0.09], pose: [-0.20, -0.15, 0], color: [0.95, 0.95, 0.9], mass: 0.2}
  - {id: menu_card, label: menu, shape: box, size: [0.10, 0.15, 0.002], pose: [-0.025, -0.18, 0], support: true, color: [0.95, 0.9, 0.75], mass: 0.01}
  - {id: chopstick_rest, label: chopstick rest, shape: box, size: [0.05, 0.015, 0.012], pose: [0.20, -0.20, 0], color: [0.3, 0.5, 0.8], mass: 0.01}
