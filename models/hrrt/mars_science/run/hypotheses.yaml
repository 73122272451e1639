# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: mars_science
stop: saturation
iterations_run: 11
members:
  - name: M0
    iteration: 0
    file: M0.yaml
    pddl:
      - M0.domain.pddl
      - M0.problem.nominal.pddl
    edits: 0
    sha256: f5fba991a609fdd6d6442e54b2934dac02b8f7dcf059d13e17e409edffba8d55
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 3
    sha256: d3e530fef80e6dda0d14597791ae294286238cd1b1c30f70df7f044230642dbc
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 6
    sha256: 91c7fc90561d3bf5974ee8521a4df2705d5bd9bcc2083d45f25a173428961154
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 6
    sha256: d698cd20b3fdb20fedb0e869f8b02dae364dc3b0c6bf25cbee8f4c200be25f21
  - name: M4
    iteration: 4
    file: M4.yaml
    pddl:
      - M4.domain.pddl
      - M4.problem.nominal.pddl
    edits: 6
    sha256: e6088bac3745314f400079739a197dcbdb809633e814ce2e12ea504803a6c59a
  - name: M5
    iteration: 5
    file: M5.yaml
    pddl:
      - M5.domain.pddl
      - M5.problem.nominal.pddl
    edits: 6
    sha256: 2f194f65a8a82b035e58cebfdb7fcd9186387f3165c549f6dbc384849c703e9f
  - name: M6
    iteration: 6
    file: M6.yaml
    pddl:
      - M6.domain.pddl
      - M6.problem.nominal.pddl
    edits: 6
    sha256: 9d0b3e86388487c8148f02a1886f32c7e16d3d838791c31a9ddb4f91e8cfd38a
  - name: M7
    iteration: 7
    file: M7.yaml
    pddl:
      - M7.domain.pddl
      - M7.problem.nominal.pddl
    edits: 6
    sha256: 80799063254caea8885b4a8ad7f6d6b4e5c377f193a8c3c37a65a5057bbab333
  - name: M8
    iteration: 8
    file: M8.yaml
    pddl:
      - M8.domain.pddl
      - M8.problem.nominal.pddl
    edits: 6
    sha256: 9f7d9131dfd3af6aba669eabed2f43edf68fa1a316ff4f8bb6f0ea5dd6a4401a
  - name: M9
    iteration: 9
    file: M9.yaml
    pddl:
      - M9.domain.pddl
      - M9.problem.nominal.pddl
    edits: 4
    sha256: fe4000cedc5c36c45fda88bcaf962b54d7924534bfea21b14a259eb4f973e302
  - name: M10
    iteration: 10
    file: M10.yaml
    pddl:
      - M10.domain.pddl
      - M10.problem.nominal.pddl
    edits: 6
    sha256: 5822666f824d7aa52721737f32f90483cc76dbbc20801fc44edf07235aa00fe2
