# Hypotheses after each HRRT level of each iteration (hrrt redteam --level-snapshots).
format: hrrt-level-snapshots/1
model: mars_science
members:
  - name: M0
    iteration: 0
    level: 0
    file: ../M0.yaml
    edits: 0
  - name: M1-L2
    iteration: 1
    level: 2
    file: M1-L2.yaml
    edits: 0
    sha256: e762822234311cdbea61da7a45258d6e3d8413069312560d9cfd08003df5db4e
  - name: M1-L3
    iteration: 1
    level: 3
    file: M1-L3.yaml
    edits: 0
    sha256: 59447e1151e3030217f7d151203420c71ef6924e5c92fe0df949bbf2c5347528
  - name: M1-L4
    iteration: 1
    level: 4
    file: M1-L4.yaml
    edits: 3
    sha256: 8bd2e5894f95072e277bd90f0567e211c471edf6e2a16108fb4b47af6983d235
  - name: M2-L2
    iteration: 2
    level: 2
    file: M2-L2.yaml
    edits: 5
    sha256: bcd07155e4fce334fd412966bbf8bb0929244fb0d855d1a2a43ac65cfcc4c9a2
  - name: M2-L3
    iteration: 2
    level: 3
    file: M2-L3.yaml
    edits: 6
    sha256: 3d3893e59a9568c603441d6e7ecd71343a5b74efcf3f19e6f39615d0625f27b6
  - name: M2-L4
    iteration: 2
    level: 4
    file: M2-L4.yaml
    edits: 9
    sha256: 67c37516cb3104a26809c2fc8cd501246c2f6e5e4878b0df03dba3ae99f846b7
  - name: M3-L2
    iteration: 3
    level: 2
    file: M3-L2.yaml
    edits: 11
    sha256: e1ae3eff2054ef7b6899b05bcfaabf4dc30ed192d895f3991e5e8610d7a0397e
  - name: M3-L3
    iteration: 3
    level: 3
    file: M3-L3.yaml
    edits: 12
    sha256: 194fa2b8d6a88b54178de25e74e72a3260713186b7e2bc9e1e338eb12b36920e
  - name: M3-L4
    iteration: 3
    level: 4
    file: M3-L4.yaml
    edits: 15
    sha256: 48fdde7d36e4b3c119f4498bd0b054186d673bf118b95c9bdf456351a6e9aceb
  - name: M4-L2
    iteration: 4
    level: 2
    file: M4-L2.yaml
    edits: 16
    sha256: 6a871e98674bc68fa5d994d97bba88afbfadc478a8420451260ac9ca7128dd0f
  - name: M4-L3
    iteration: 4
    level: 3
    file: M4-L3.yaml
    edits: 17
    sha256: a28adbdc25730489757c4a2a7f0eb535a57fa2e6add3c8a63491e02ae498f8e5
  - name: M4-L4
    iteration: 4
    level: 4
    file: M4-L4.yaml
    edits: 21
    sha256: ed75f3e49fda90b435eb7a8a657c513ee0975e86523b9005fe72c03756242ae7
  - name: M5-L2
    iteration: 5
    level: 2
    file: M5-L2.yaml
    edits: 22
    sha256: ada3f5c305ed3e722d9e61ab3ce03cde37a31593e8c734a35ae0687e8afdea52
  - name: M5-L3
    iteration: 5
    level: 3
    file: M5-L3.yaml
    edits: 24
    sha256: 15ac628103707326b0166ccd2efd3ad90ef7abad9c752b42fcd60d97b3b96fa6
  - name: M5-L4
    iteration: 5
    level: 4
    file: M5-L4.yaml
    edits: 27
    sha256: 5fc039939808a998569bfd678b51a9342c09aa64d13e2d54efc0f1075efae828
  - name: M6-L2
    iteration: 6
    level: 2
    file: M6-L2.yaml
    edits: 28
    sha256: fec4503fd95b84dc8d14f17868ed4aa5df94cd904c7ba591876026bd91497753
  - name: M6-L3
    iteration: 6
    level: 3
    file: M6-L3.yaml
    edits: 30
    sha256: 36313ce74f6898929561b058b7a1ca92934075ab50e083e3a70d91184b5b37e4
  - name: M6-L4
    iteration: 6
    level: 4
    file: M6-L4.yaml
    edits: 33
    sha256: 647bdcb95962df93cf8707a63e2162cc470356c055f30dfb686faf94382bfd23
  - name: M7-L2
    iteration: 7
    level: 2
    file: M7-L2.yaml
    edits: 35
    sha256: 1ad88a5802e15acf7651c1bafd5d9df6ba25f1119a16ba6b1d9fe2006f6dc08e
  - name: M7-L3
    iteration: 7
    level: 3
    file: M7-L3.yaml
    edits: 36
    sha256: ede0b970d40177ed53ca6da18b157733adcb809d4b8f9fb6f39ea6c8acaaaf87
  - name: M7-L4
    iteration: 7
    level: 4
    file: M7-L4.yaml
    edits: 39
    sha256: 5d441cb84222a71a808ed3cc08d4e50394f79d33e2079e24249125d01111308a
  - name: M8-L2
    iteration: 8
    level: 2
    file: M8-L2.yaml
    edits: 40
    sha256: 83e82126684a3f851ea2860138b1d13cd20a2eaaab0d22291ac19239f1f23d3d
  - name: M8-L3
    iteration: 8
    level: 3
    file: M8-L3.yaml
    edits: 42
    sha256: daefff4efc05411d0ef87dda0f56e09b98571b7dc6295200f47c601a799a3459
  - name: M8-L4
    iteration: 8
    level: 4
    file: M8-L4.yaml
    edits: 45
    sha256: b3e45d73df5492d7f14a2c82d046c954ac9bfbb700364f10e52a150ad4129c52
  - name: M9-L2
    iteration: 9
    level: 2
    file: M9-L2.yaml
    edits: 46
    sha256: 0cad0bcf7fa83e014a1a3fc7598e47677a490f2e17c99abbba246eff628155d0
  - name: M9-L3
    iteration: 9
    level: 3
    file: M9-L3.yaml
    edits: 49
    sha256: deb4b6a61b15169d85abfd12e6bcbf82917ca6dac63a4cae618e2e0f5892291b
  - name: M9-L4
    iteration: 9
    level: 4
    file: M9-L4.yaml
    edits: 49
    sha256: 6dd1a99432488b96c52841f859b0943bc0cca96197dfa39dbf769edc4754ebf3
  - name: M10-L2
    iteration: 10
    level: 2
    file: M10-L2.yaml
    edits: 50
    sha256: 5456652f99431cff4acc35079a13c19b74a407ca43dd3d4aa9631606d3df4fa6
  - name: M10-L3
    iteration: 10
    level: 3
    file: M10-L3.yaml
    edits: 51
    sha256: 1382a5413fd604fe84d41438c36e04c79b9d2d82a58af219253f25ae8c44ec14
  - name: M10-L4
    iteration: 10
    level: 4
    file: M10-L4.yaml
    edits: 55
    sha256: 686419595bf29baaa657173bde5feff3f8a0e18cea33cce493c5f89cebea4e2a
