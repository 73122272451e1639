# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: ai_captain
stop: saturation
iterations_run: 4
members:
  - name: M0
    iteration: 0
    file: M0.yaml
    pddl:
      - M0.domain.pddl
      - M0.problem.nominal.pddl
    edits: 0
    sha256: 60538309fb513b4088e6328a699225ee36887a6b59fb91e105da5a0f82dfd082
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 18
    sha256: 1d52429bdf9362ee005d7797e27a7f942d54113b53d5213356e4440e97658a34
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 4
    sha256: 2be294789af5c215d8238f0b217e444dbcdaf6a4e9245f15b48388ef14bc0c86
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 4
    sha256: 4cb1dde336f7832920b9b2cef0732be52fcb083b2f51e83fe4a20ce0df9beb57
