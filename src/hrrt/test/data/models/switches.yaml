# Toy model with known answers (see test_levels.py): 4 reachable states, 5 possibilities,
# 2 entering the unsafe condition `both`, the action `never` never applies.
format: hrrt-model/1
name: switches
facts: [a, b, c, d]
initial:
  - name: start
goal: {b: true}
actions:
  - {name: set_a, pre: {a: false}, add: [a]}
  - {name: clear_a, pre: {a: true}, delete: [a]}
  - {name: set_b, pre: {a: true, b: false}, add: [b, d]}
  - {name: never, pre: {c: true}, add: [b]}
unsafe:
  - {name: both, when: {a: true, b: true}}
