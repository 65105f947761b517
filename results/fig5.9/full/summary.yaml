# fig5.9 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.9
profile: full
learning_curves:
  - learner: esfq
    delay: 27
    episode: 1
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 2
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 3
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 4
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 5
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 6
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 7
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 8
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 9
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 10
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 11
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 12
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 13
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 14
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 15
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 16
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 17
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 18
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 19
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 20
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 21
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 22
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 23
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 24
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 25
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 26
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 27
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 28
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 29
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 30
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 31
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 32
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 33
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 34
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 35
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 36
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 37
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 38
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 39
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 40
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 41
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 42
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 43
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 44
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 45
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 46
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 47
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 48
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 49
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 50
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 51
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 52
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 53
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 54
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 55
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 56
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 57
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 58
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 59
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 60
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 61
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 62
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 63
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 64
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 65
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 66
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 67
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 68
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 69
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 70
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 71
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 72
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 73
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 74
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 75
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 76
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 77
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 78
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 79
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 80
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 81
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 82
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 83
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 84
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 85
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 86
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 87
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 88
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 89
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 90
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 91
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 92
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 93
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 94
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 95
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 96
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 97
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 98
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 99
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 100
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 101
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 102
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 103
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 104
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 105
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 106
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 107
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 108
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 109
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 110
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 111
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 112
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 113
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 114
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 115
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 116
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 117
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 118
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 119
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 120
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 121
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 122
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 123
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 124
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 125
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 126
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 127
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 128
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 129
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 130
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 131
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 132
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 133
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 134
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 135
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 136
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 137
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 138
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 139
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 140
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 141
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 142
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 143
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 144
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 145
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 146
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 147
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 148
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 149
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 150
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 151
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 152
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 153
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 154
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 155
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 156
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 157
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 158
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 159
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 160
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 161
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 162
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 163
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 164
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 165
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 166
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 167
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 168
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 169
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 170
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 171
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 172
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 173
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 174
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 175
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 176
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 177
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 178
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 179
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 180
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 181
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 182
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 183
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 184
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 185
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 186
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 187
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 188
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 189
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 190
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 191
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 192
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 193
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 194
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 195
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 196
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 197
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 198
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 199
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq
    delay: 27
    episode: 200
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 1
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 2
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 3
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 4
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 5
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 6
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 7
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 8
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 9
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 10
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 11
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 12
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 13
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 14
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 15
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 16
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 17
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 18
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 19
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 20
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 21
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 22
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 23
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 24
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 25
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 26
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 27
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 28
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 29
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 30
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 31
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 32
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 33
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 34
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 35
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 36
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 37
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 38
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 39
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 40
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 41
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 42
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 43
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 44
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 45
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 46
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 47
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 48
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 49
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 50
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 51
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 52
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 53
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 54
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 55
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 56
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 57
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 58
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 59
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 60
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 61
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 62
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 63
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 64
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 65
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 66
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 67
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 68
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 69
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 70
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 71
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 72
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 73
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 74
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 75
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 76
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 77
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 78
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 79
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 80
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 81
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 82
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 83
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 84
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 85
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 86
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 87
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 88
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 89
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 90
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 91
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 92
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 93
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 94
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 95
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 96
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 97
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 98
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 99
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 100
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 101
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 102
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 103
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 104
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 105
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 106
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 107
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 108
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 109
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 110
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 111
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 112
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 113
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 114
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 115
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 116
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 117
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 118
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 119
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 120
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 121
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 122
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 123
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 124
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 125
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 126
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 127
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 128
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 129
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 130
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 131
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 132
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 133
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 134
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 135
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 136
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 137
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 138
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 139
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 140
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 141
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 142
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 143
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 144
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 145
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 146
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 147
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 148
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 149
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 150
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 151
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 152
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 153
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 154
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 155
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 156
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 157
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 158
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 159
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 160
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 161
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 162
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 163
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 164
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 165
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 166
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 167
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 168
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 169
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 170
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 171
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 172
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 173
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 174
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 175
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 176
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 177
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 178
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 179
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 180
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 181
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 182
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 183
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 184
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 185
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 186
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 187
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 188
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 189
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 190
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 191
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 192
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 193
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 194
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 195
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 196
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 197
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 198
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 199
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-action-feedback
    delay: 27
    episode: 200
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 1
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 2
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 3
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 4
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 5
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 6
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 7
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 8
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 9
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 10
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 11
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 12
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 13
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 14
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 15
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 16
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 17
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 18
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 19
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 20
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 21
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 22
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 23
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 24
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 25
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 26
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 27
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 28
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 29
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 30
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 31
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 32
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 33
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 34
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 35
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 36
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 37
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 38
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 39
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 40
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 41
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 42
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 43
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 44
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 45
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 46
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 47
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 48
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 49
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 50
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 51
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 52
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 53
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 54
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 55
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 56
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 57
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 58
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 59
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 60
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 61
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 62
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 63
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 64
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 65
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 66
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 67
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 68
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 69
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 70
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 71
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 72
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 73
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 74
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 75
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 76
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 77
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 78
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 79
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 80
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 81
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 82
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 83
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 84
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 85
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 86
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 87
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 88
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 89
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 90
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 91
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 92
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 93
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 94
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 95
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 96
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 97
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 98
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 99
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 100
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 101
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 102
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 103
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 104
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 105
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 106
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 107
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 108
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 109
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 110
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 111
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 112
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 113
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 114
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 115
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 116
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 117
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 118
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 119
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 120
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 121
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 122
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 123
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 124
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 125
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 126
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 127
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 128
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 129
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 130
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 131
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 132
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 133
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 134
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 135
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 136
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 137
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 138
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 139
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 140
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 141
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 142
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 143
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 144
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 145
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 146
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 147
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 148
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 149
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 150
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 151
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 152
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 153
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 154
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 155
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 156
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 157
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 158
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 159
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 160
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 161
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 162
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 163
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 164
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 165
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 166
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 167
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 168
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 169
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 170
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 171
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 172
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 173
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 174
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 175
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 176
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 177
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 178
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 179
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 180
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 181
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 182
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 183
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 184
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 185
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 186
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 187
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 188
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 189
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 190
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 191
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 192
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 193
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 194
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 195
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 196
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 197
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 198
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 199
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended
    delay: 27
    episode: 200
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 1
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 2
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 3
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 4
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 5
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 6
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 7
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 8
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 9
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 10
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 11
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 12
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 13
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 14
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 15
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 16
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 17
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 18
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 19
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 20
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 21
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 22
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 23
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 24
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 25
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 26
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 27
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 28
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 29
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 30
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 31
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 32
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 33
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 34
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 35
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 36
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 37
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 38
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 39
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 40
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 41
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 42
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 43
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 44
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 45
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 46
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 47
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 48
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 49
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 50
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 51
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 52
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 53
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 54
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 55
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 56
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 57
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 58
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 59
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 60
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 61
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 62
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 63
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 64
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 65
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 66
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 67
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 68
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 69
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 70
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 71
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 72
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 73
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 74
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 75
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 76
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 77
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 78
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 79
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 80
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 81
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 82
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 83
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 84
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 85
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 86
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 87
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 88
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 89
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 90
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 91
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 92
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 93
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 94
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 95
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 96
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 97
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 98
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 99
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 100
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 101
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 102
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 103
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 104
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 105
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 106
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 107
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 108
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 109
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 110
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 111
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 112
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 113
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 114
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 115
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 116
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 117
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 118
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 119
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 120
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 121
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 122
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 123
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 124
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 125
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 126
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 127
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 128
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 129
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 130
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 131
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 132
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 133
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 134
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 135
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 136
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 137
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 138
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 139
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 140
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 141
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 142
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 143
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 144
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 145
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 146
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 147
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 148
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 149
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 150
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 151
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 152
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 153
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 154
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 155
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 156
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 157
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 158
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 159
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 160
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 161
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 162
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 163
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 164
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 165
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 166
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 167
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 168
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 169
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 170
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 171
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 172
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 173
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 174
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 175
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 176
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 177
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 178
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 179
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 180
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 181
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 182
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 183
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 184
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 185
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 186
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 187
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 188
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 189
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 190
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 191
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 192
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 193
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 194
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 195
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 196
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 197
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 198
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 199
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    episode: 200
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 1
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 2
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 3
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 4
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 5
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 6
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 7
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 8
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 9
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 10
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 11
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 12
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 13
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 14
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 15
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 16
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 17
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 18
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 19
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 20
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 21
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 22
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 23
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 24
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 25
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 26
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 27
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 28
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 29
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 30
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 31
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 32
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 33
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 34
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 35
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 36
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 37
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 38
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 39
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 40
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 41
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 42
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 43
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 44
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 45
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 46
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 47
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 48
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 49
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 50
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 51
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 52
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 53
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 54
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 55
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 56
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 57
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 58
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 59
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 60
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 61
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 62
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 63
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 64
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 65
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 66
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 67
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 68
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 69
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 70
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 71
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 72
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 73
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 74
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 75
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 76
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 77
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 78
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 79
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 80
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 81
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 82
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 83
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 84
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 85
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 86
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 87
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 88
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 89
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 90
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 91
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 92
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 93
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 94
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 95
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 96
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 97
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 98
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 99
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 100
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 101
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 102
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 103
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 104
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 105
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 106
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 107
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 108
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 109
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 110
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 111
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 112
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 113
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 114
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 115
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 116
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 117
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 118
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 119
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 120
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 121
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 122
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 123
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 124
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 125
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 126
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 127
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 128
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 129
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 130
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 131
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 132
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 133
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 134
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 135
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 136
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 137
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 138
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 139
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 140
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 141
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 142
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 143
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 144
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 145
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 146
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 147
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 148
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 149
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 150
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 151
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 152
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 153
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 154
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 155
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 156
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 157
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 158
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 159
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 160
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 161
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 162
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 163
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 164
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 165
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 166
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 167
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 168
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 169
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 170
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 171
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 172
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 173
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 174
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 175
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 176
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 177
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 178
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 179
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 180
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 181
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 182
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 183
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 184
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 185
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 186
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 187
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 188
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 189
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 190
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 191
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 192
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 193
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 194
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 195
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 196
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 197
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 198
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 199
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-searched
    delay: 27
    episode: 200
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 1
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 2
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 3
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 4
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 5
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 6
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 7
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 8
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 9
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 10
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 11
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 12
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 13
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 14
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 15
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 16
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 17
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 18
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 19
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 20
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 21
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 22
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 23
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 24
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 25
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 26
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 27
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 28
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 29
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 30
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 31
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 32
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 33
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 34
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 35
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 36
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 37
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 38
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 39
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 40
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 41
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 42
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 43
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 44
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 45
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 46
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 47
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 48
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 49
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 50
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 51
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 52
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 53
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 54
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 55
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 56
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 57
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 58
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 59
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 60
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 61
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 62
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 63
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 64
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 65
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 66
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 67
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 68
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 69
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 70
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 71
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 72
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 73
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 74
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 75
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 76
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 77
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 78
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 79
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 80
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 81
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 82
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 83
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 84
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 85
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 86
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 87
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 88
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 89
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 90
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 91
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 92
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 93
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 94
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 95
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 96
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 97
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 98
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 99
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 100
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 101
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 102
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 103
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 104
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 105
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 106
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 107
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 108
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 109
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 110
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 111
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 112
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 113
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 114
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 115
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 116
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 117
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 118
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 119
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 120
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 121
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 122
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 123
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 124
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 125
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 126
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 127
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 128
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 129
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 130
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 131
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 132
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 133
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 134
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 135
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 136
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 137
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 138
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 139
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 140
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 141
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 142
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 143
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 144
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 145
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 146
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 147
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 148
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 149
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 150
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 151
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 152
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 153
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 154
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 155
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 156
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 157
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 158
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 159
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 160
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 161
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 162
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 163
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 164
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 165
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 166
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 167
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 168
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 169
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 170
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 171
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 172
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 173
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 174
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 175
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 176
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 177
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 178
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 179
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 180
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 181
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 182
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 183
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 184
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 185
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 186
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 187
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 188
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 189
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 190
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 191
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 192
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 193
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 194
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 195
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 196
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 197
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 198
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 199
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: esfq-washout-1
    delay: 27
    episode: 200
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 1
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 2
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 3
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 4
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 5
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 6
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 7
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 8
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 9
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 10
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 11
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 12
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 13
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 14
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 15
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 16
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 17
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 18
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 19
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 20
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 21
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 22
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 23
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 24
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 25
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 26
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 27
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 28
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 29
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 30
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 31
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 32
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 33
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 34
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 35
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 36
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 37
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 38
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 39
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 40
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 41
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 42
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 43
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 44
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 45
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 46
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 47
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 48
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 49
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 50
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 51
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 52
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 53
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 54
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 55
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 56
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 57
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 58
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 59
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 60
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 61
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 62
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 63
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 64
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 65
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 66
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 67
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 68
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 69
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 70
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 71
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 72
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 73
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 74
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 75
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 76
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 77
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 78
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 79
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 80
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 81
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 82
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 83
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 84
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 85
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 86
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 87
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 88
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 89
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 90
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 91
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 92
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 93
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 94
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 95
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 96
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 97
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 98
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 99
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 100
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 101
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 102
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 103
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 104
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 105
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 106
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 107
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 108
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 109
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 110
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 111
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 112
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 113
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 114
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 115
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 116
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 117
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 118
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 119
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 120
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 121
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 122
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 123
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 124
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 125
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 126
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 127
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 128
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 129
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 130
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 131
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 132
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 133
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 134
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 135
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 136
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 137
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 138
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 139
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 140
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 141
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 142
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 143
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 144
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 145
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 146
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 147
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 148
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 149
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 150
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 151
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 152
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 153
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 154
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 155
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 156
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 157
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 158
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 159
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 160
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 161
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 162
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 163
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 164
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 165
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 166
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 167
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 168
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 169
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 170
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 171
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 172
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 173
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 174
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 175
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 176
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 177
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 178
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 179
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 180
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 181
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 182
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 183
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 184
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 185
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 186
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 187
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 188
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 189
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 190
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 191
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 192
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 193
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 194
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 195
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 196
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 197
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 198
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 199
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-augmented
    delay: 27
    episode: 200
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 1
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 2
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 3
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 4
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 5
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 6
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 7
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 8
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 9
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 10
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 11
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 12
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 13
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 14
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 15
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 16
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 17
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 18
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 19
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 20
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 21
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 22
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 23
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 24
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 25
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 26
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 27
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 28
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 29
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 30
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 31
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 32
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 33
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 34
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 35
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 36
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 37
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 38
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 39
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 40
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 41
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 42
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 43
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 44
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 45
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 46
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 47
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 48
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 49
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 50
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 51
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 52
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 53
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 54
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 55
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 56
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 57
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 58
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 59
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 60
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 61
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 62
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 63
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 64
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 65
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 66
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 67
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 68
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 69
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 70
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 71
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 72
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 73
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 74
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 75
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 76
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 77
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 78
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 79
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 80
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 81
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 82
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 83
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 84
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 85
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 86
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 87
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 88
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 89
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 90
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 91
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 92
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 93
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 94
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 95
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 96
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 97
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 98
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 99
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 100
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 101
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 102
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 103
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 104
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 105
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 106
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 107
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 108
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 109
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 110
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 111
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 112
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 113
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 114
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 115
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 116
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 117
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 118
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 119
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 120
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 121
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 122
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 123
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 124
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 125
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 126
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 127
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 128
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 129
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 130
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 131
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 132
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 133
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 134
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 135
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 136
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 137
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 138
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 139
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 140
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 141
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 142
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 143
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 144
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 145
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 146
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 147
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 148
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 149
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 150
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 151
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 152
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 153
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 154
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 155
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 156
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 157
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 158
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 159
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 160
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 161
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 162
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 163
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 164
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 165
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 166
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 167
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 168
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 169
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 170
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 171
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 172
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 173
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 174
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 175
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 176
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 177
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 178
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 179
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 180
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 181
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 182
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 183
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 184
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 185
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 186
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 187
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 188
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 189
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 190
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 191
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 192
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 193
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 194
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 195
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 196
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 197
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 198
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 199
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-delay-line
    delay: 27
    episode: 200
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 1
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 2
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 3
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 4
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 5
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 6
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 7
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 8
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 9
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 10
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 11
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 12
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 13
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 14
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 15
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 16
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 17
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 18
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 19
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 20
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 21
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 22
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 23
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 24
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 25
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 26
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 27
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 28
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 29
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 30
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 31
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 32
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 33
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 34
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 35
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 36
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 37
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 38
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 39
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 40
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 41
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 42
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 43
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 44
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 45
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 46
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 47
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 48
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 49
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 50
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 51
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 52
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 53
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 54
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 55
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 56
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 57
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 58
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 59
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 60
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 61
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 62
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 63
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 64
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 65
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 66
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 67
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 68
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 69
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 70
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 71
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 72
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 73
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 74
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 75
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 76
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 77
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 78
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 79
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 80
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 81
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 82
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 83
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 84
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 85
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 86
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 87
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 88
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 89
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 90
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 91
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 92
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 93
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 94
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 95
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 96
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 97
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 98
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 99
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 100
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 101
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 102
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 103
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 104
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 105
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 106
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 107
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 108
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 109
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 110
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 111
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 112
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 113
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 114
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 115
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 116
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 117
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 118
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 119
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 120
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 121
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 122
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 123
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 124
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 125
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 126
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 127
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 128
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 129
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 130
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 131
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 132
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 133
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 134
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 135
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 136
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 137
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 138
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 139
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 140
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 141
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 142
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 143
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 144
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 145
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 146
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 147
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 148
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 149
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 150
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 151
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 152
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 153
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 154
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 155
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 156
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 157
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 158
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 159
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 160
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 161
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 162
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 163
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 164
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 165
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 166
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 167
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 168
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 169
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 170
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 171
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 172
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 173
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 174
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 175
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 176
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 177
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 178
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 179
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 180
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 181
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 182
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 183
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 184
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 185
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 186
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 187
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 188
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 189
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 190
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 191
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 192
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 193
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 194
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 195
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 196
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 197
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 198
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 199
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
  - learner: nfq-memoryless
    delay: 27
    episode: 200
    seeds: 10
    mean_goal_reach_pct: 0.00
    std_goal_reach_pct: 0.00
