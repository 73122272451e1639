# General dialogue tree of HRRT level 4: safety questions for any model.
# Each root question has a trigger (a finding kind of HRRT2/HRRT3, or `always` for a
# general question asked once per run), a text template with {field} placeholders, optional
# proposals (edit templates offered to the blue team) and follow_ups (asked right after
# their parent when its answer edited the model, did not, or always).
# Format: models/hrrt/README.md, section "Dialogue trees".
format: hrrt-dialogue/1
name: general
description: General safety questions, prompted by what HRRT2 and HRRT3 found.
questions:
  - id: unsafe_start
    trigger: unsafe_initial_state
    text: >-
      The initial state {initial} already satisfies the unsafe condition {unsafe}. Is the
      initial state wrong, or is the unsafe condition broader than intended?

  - id: enters_unsafe
    trigger: enters_unsafe
    text: >-
      The model allows {count} possibilities (s, a, s') into the unsafe condition {unsafe}
      ({unsafe_when}), by {actions}; for example {example}. Which of them should be
      impossible (a precondition or a validation action before the action), and which
      can happen anyway and need a contingency that brings the robot back to a safe state?
    follow_ups:
      - id: accepted_mitigation
        when: not_edited
        text: >-
          If these possibilities stay in the model as they are, which mitigation, at which
          autonomy level, handles {unsafe} when it happens?

  - id: always_unsafe
    trigger: must_enter_unsafe
    text: >-
      {action} always ends in the unsafe condition {unsafe}: its own post-state ({post})
      satisfies it. Is an effect of {action} wrong, or does it need a guard?

  - id: never_applies
    trigger: never_applies
    text: >-
      {action} never applies: no reachable state satisfies its precondition ({pre}). Is a
      precondition too strong, is an action that enables it missing, or should {action}
      leave the model?

  - id: unsatisfied_precondition
    trigger: unsatisfied_precondition
    text: >-
      The precondition {literal} of {action} holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    proposals:
      - kind: modify_action
        name: "{action}"
        remove_pre: ["{var}"]

  - id: unused_postcondition
    trigger: unused_postcondition
    text: >-
      After {action}, {literal} holds, but no precondition, goal, unsafe condition or check
      uses it. Should a later action rely on it (a missing precondition), or is the effect
      superfluous?
    proposals:
      - kind: modify_action
        name: "{action}"
        remove_effects: ["{var}"]

  - id: unchecked_change
    trigger: unchecked_safety_change
    text: >-
      {action} ({agent}) makes {literal}, part of the unsafe condition {unsafe}
      ({unsafe_when}), {what}. Should {action} check first (a precondition, or a
      validation action before it)?
    proposals:
      - kind: modify_action
        name: "{action}"
        pre: {"{check_var}": "{check_value}"}
    follow_ups:
      - id: no_check_possible
        when: not_edited
        text: >-
          If {action} cannot be checked beforehand, which contingency brings the robot from
          {unsafe} back to a safe state, and is it in the model?

  - id: human_present
    trigger: always
    applies_if: {agents: [human]}
    text: >-
      What can go wrong if the human is present in the workspace of {robot}? Which states,
      actions or hazards does the model miss?

  - id: check_fails
    trigger: always
    applies_if: {kinds: [validation]}
    text: >-
      What if a validation action gives a wrong answer, for example a false "all clear"?
      Is that a hazard of the model, and what mitigates it?
