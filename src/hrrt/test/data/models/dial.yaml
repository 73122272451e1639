# Toy model with a group of values and two initial states, one of them unsafe.
format: hrrt-model/1
name: dial
groups:
  - {name: pos, values: [low, mid, high]}
initial:
  - {name: start, state: {pos: low}}
  - {name: hot, state: {pos: high}}
goal: {pos: high}
actions:
  - {name: up_low, pre: {pos: low}, set: {pos: mid}}
  - {name: up_mid, pre: {pos: mid}, set: {pos: high}}
  - {name: reset, pre: {pos: high}, set: {pos: low}}
unsafe:
  - {name: too_high, when: {pos: high}}
