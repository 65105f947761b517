# probe-choice (full profile): the numbers its figure shows; floats to 2 decimals
target: probe-choice
profile: full
probe_choice:
  - member: feedback@01
    size: 20.00
    least_r2: 0.24
    qualifies: false
    chosen: false
  - member: feedback@02
    size: 20.00
    least_r2: 0.25
    qualifies: false
    chosen: false
  - member: feedback@03
    size: 50.00
    least_r2: 0.43
    qualifies: false
    chosen: false
  - member: feedback@04
    size: 50.00
    least_r2: 0.43
    qualifies: false
    chosen: false
  - member: feedback@05
    size: 100.00
    least_r2: 0.45
    qualifies: false
    chosen: false
  - member: feedback@06
    size: 100.00
    least_r2: 0.45
    qualifies: false
    chosen: false
  - member: feedback@07
    size: 200.00
    least_r2: 0.48
    qualifies: false
    chosen: false
  - member: feedback@08
    size: 200.00
    least_r2: 0.49
    qualifies: false
    chosen: false
  - member: feedback@09
    size: 500.00
    least_r2: 0.71
    qualifies: false
    chosen: false
  - member: feedback@10
    size: 500.00
    least_r2: 0.76
    qualifies: false
    chosen: false
  - member: feedback@11
    size: 20.00
    least_r2: 0.00
    qualifies: false
    chosen: false
  - member: feedback@12
    size: 20.00
    least_r2: 0.00
    qualifies: false
    chosen: false
  - member: feedback@13
    size: 50.00
    least_r2: 0.27
    qualifies: false
    chosen: false
  - member: feedback@14
    size: 50.00
    least_r2: 0.34
    qualifies: false
    chosen: false
  - member: feedback@15
    size: 100.00
    least_r2: 0.81
    qualifies: false
    chosen: false
  - member: feedback@16
    size: 100.00
    least_r2: 0.86
    qualifies: false
    chosen: false
  - member: feedback@17
    size: 200.00
    least_r2: 0.98
    qualifies: true
    chosen: false
  - member: feedback@18
    size: 200.00
    least_r2: 0.98
    qualifies: true
    chosen: false
  - member: feedback@19
    size: 500.00
    least_r2: 1.00
    qualifies: true
    chosen: false
  - member: feedback@20
    size: 500.00
    least_r2: 1.00
    qualifies: true
    chosen: false
  - member: feedback@21
    size: 20.00
    least_r2: 0.27
    qualifies: false
    chosen: false
  - member: feedback@22
    size: 20.00
    least_r2: 0.28
    qualifies: false
    chosen: false
  - member: feedback@23
    size: 50.00
    least_r2: 0.43
    qualifies: false
    chosen: false
  - member: feedback@24
    size: 50.00
    least_r2: 0.43
    qualifies: false
    chosen: false
  - member: feedback@25
    size: 100.00
    least_r2: 0.45
    qualifies: false
    chosen: false
  - member: feedback@26
    size: 100.00
    least_r2: 0.45
    qualifies: false
    chosen: false
  - member: feedback@27
    size: 200.00
    least_r2: 0.47
    qualifies: false
    chosen: false
  - member: feedback@28
    size: 200.00
    least_r2: 0.47
    qualifies: false
    chosen: false
  - member: feedback@29
    size: 500.00
    least_r2: 0.72
    qualifies: false
    chosen: false
  - member: feedback@30
    size: 500.00
    least_r2: 0.77
    qualifies: false
    chosen: false
  - member: feedback@31
    size: 20.00
    least_r2: 0.00
    qualifies: false
    chosen: false
  - member: feedback@32
    size: 20.00
    least_r2: 0.01
    qualifies: false
    chosen: false
  - member: feedback@33
    size: 50.00
    least_r2: 0.26
    qualifies: false
    chosen: false
  - member: feedback@34
    size: 50.00
    least_r2: 0.34
    qualifies: false
    chosen: false
  - member: feedback@35
    size: 100.00
    least_r2: 0.77
    qualifies: false
    chosen: false
  - member: feedback@36
    size: 100.00
    least_r2: 0.83
    qualifies: false
    chosen: false
  - member: feedback@37
    size: 200.00
    least_r2: 0.98
    qualifies: true
    chosen: false
  - member: feedback@38
    size: 200.00
    least_r2: 0.99
    qualifies: true
    chosen: false
  - member: feedback@39
    size: 500.00
    least_r2: 1.00
    qualifies: true
    chosen: false
  - member: feedback@40
    size: 500.00
    least_r2: 1.00
    qualifies: true
    chosen: false
  - member: feedback@41
    size: 20.00
    least_r2: 0.39
    qualifies: false
    chosen: false
  - member: feedback@42
    size: 20.00
    least_r2: 0.39
    qualifies: false
    chosen: false
  - member: feedback@43
    size: 50.00
    least_r2: 0.50
    qualifies: false
    chosen: false
  - member: feedback@44
    size: 50.00
    least_r2: 0.51
    qualifies: false
    chosen: false
  - member: feedback@45
    size: 100.00
    least_r2: 0.68
    qualifies: false
    chosen: false
  - member: feedback@46
    size: 100.00
    least_r2: 0.69
    qualifies: false
    chosen: false
  - member: feedback@47
    size: 200.00
    least_r2: 0.86
    qualifies: false
    chosen: false
  - member: feedback@48
    size: 200.00
    least_r2: 0.87
    qualifies: false
    chosen: false
  - member: feedback@49
    size: 500.00
    least_r2: 0.92
    qualifies: false
    chosen: false
  - member: feedback@50
    size: 500.00
    least_r2: 0.90
    qualifies: false
    chosen: false
  - member: feedback@51
    size: 20.00
    least_r2: 0.62
    qualifies: false
    chosen: false
  - member: feedback@52
    size: 20.00
    least_r2: 0.65
    qualifies: false
    chosen: false
  - member: feedback@53
    size: 50.00
    least_r2: 0.91
    qualifies: false
    chosen: false
  - member: feedback@54
    size: 50.00
    least_r2: 0.90
    qualifies: false
    chosen: false
  - member: feedback@55
    size: 100.00
    least_r2: 0.97
    qualifies: true
    chosen: false
  - member: feedback@56
    size: 100.00
    least_r2: 0.97
    qualifies: true
    chosen: false
  - member: feedback@57
    size: 200.00
    least_r2: 0.99
    qualifies: true
    chosen: false
  - member: feedback@58
    size: 200.00
    least_r2: 0.98
    qualifies: true
    chosen: false
  - member: feedback@59
    size: 500.00
    least_r2: 1.00
    qualifies: true
    chosen: false
  - member: feedback@60
    size: 500.00
    least_r2: 0.99
    qualifies: true
    chosen: false
  - member: feedback@61
    size: 20.00
    least_r2: 0.41
    qualifies: false
    chosen: false
  - member: feedback@62
    size: 20.00
    least_r2: 0.41
    qualifies: false
    chosen: false
  - member: feedback@63
    size: 50.00
    least_r2: 0.49
    qualifies: false
    chosen: false
  - member: feedback@64
    size: 50.00
    least_r2: 0.50
    qualifies: false
    chosen: false
  - member: feedback@65
    size: 100.00
    least_r2: 0.64
    qualifies: false
    chosen: false
  - member: feedback@66
    size: 100.00
    least_r2: 0.65
    qualifies: false
    chosen: false
  - member: feedback@67
    size: 200.00
    least_r2: 0.86
    qualifies: false
    chosen: false
  - member: feedback@68
    size: 200.00
    least_r2: 0.86
    qualifies: false
    chosen: false
  - member: feedback@69
    size: 500.00
    least_r2: 0.95
    qualifies: true
    chosen: false
  - member: feedback@70
    size: 500.00
    least_r2: 0.95
    qualifies: true
    chosen: false
  - member: feedback@71
    size: 20.00
    least_r2: 0.68
    qualifies: false
    chosen: false
  - member: feedback@72
    size: 20.00
    least_r2: 0.70
    qualifies: false
    chosen: false
  - member: feedback@73
    size: 50.00
    least_r2: 0.91
    qualifies: false
    chosen: false
  - member: feedback@74
    size: 50.00
    least_r2: 0.91
    qualifies: false
    chosen: false
  - member: feedback@75
    size: 100.00
    least_r2: 0.97
    qualifies: true
    chosen: true
  - member: feedback@76
    size: 100.00
    least_r2: 0.97
    qualifies: true
    chosen: false
  - member: feedback@77
    size: 200.00
    least_r2: 0.99
    qualifies: true
    chosen: false
  - member: feedback@78
    size: 200.00
    least_r2: 0.99
    qualifies: true
    chosen: false
  - member: feedback@79
    size: 500.00
    least_r2: 1.00
    qualifies: true
    chosen: false
  - member: feedback@80
    size: 500.00
    least_r2: 1.00
    qualifies: true
    chosen: false
