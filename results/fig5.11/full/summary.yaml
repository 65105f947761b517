# fig5.11 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.11
profile: full
learning_curves:
  - learner: esfq-ridge
    delay: 2
    episode: 1
    seeds: 10
    mean_goal_reach_pct: 12.70
    std_goal_reach_pct: 26.58
  - learner: esfq-ridge
    delay: 2
    episode: 2
    seeds: 10
    mean_goal_reach_pct: 18.20
    std_goal_reach_pct: 14.76
  - learner: esfq-ridge
    delay: 2
    episode: 3
    seeds: 10
    mean_goal_reach_pct: 7.60
    std_goal_reach_pct: 7.37
  - learner: esfq-ridge
    delay: 2
    episode: 4
    seeds: 10
    mean_goal_reach_pct: 6.10
    std_goal_reach_pct: 6.54
  - learner: esfq-ridge
    delay: 2
    episode: 5
    seeds: 10
    mean_goal_reach_pct: 12.10
    std_goal_reach_pct: 18.35
  - learner: esfq-ridge
    delay: 2
    episode: 6
    seeds: 10
    mean_goal_reach_pct: 13.30
    std_goal_reach_pct: 24.88
  - learner: esfq-ridge
    delay: 2
    episode: 7
    seeds: 10
    mean_goal_reach_pct: 18.70
    std_goal_reach_pct: 28.50
  - learner: esfq-ridge
    delay: 2
    episode: 8
    seeds: 10
    mean_goal_reach_pct: 15.40
    std_goal_reach_pct: 27.64
  - learner: esfq-ridge
    delay: 2
    episode: 9
    seeds: 10
    mean_goal_reach_pct: 9.00
    std_goal_reach_pct: 15.17
  - learner: esfq-ridge
    delay: 2
    episode: 10
    seeds: 10
    mean_goal_reach_pct: 9.20
    std_goal_reach_pct: 17.03
  - learner: esfq-ridge
    delay: 2
    episode: 11
    seeds: 10
    mean_goal_reach_pct: 10.40
    std_goal_reach_pct: 17.02
  - learner: esfq-ridge
    delay: 2
    episode: 12
    seeds: 10
    mean_goal_reach_pct: 12.10
    std_goal_reach_pct: 17.75
  - learner: esfq-ridge
    delay: 2
    episode: 13
    seeds: 10
    mean_goal_reach_pct: 9.20
    std_goal_reach_pct: 12.52
  - learner: esfq-ridge
    delay: 2
    episode: 14
    seeds: 10
    mean_goal_reach_pct: 9.40
    std_goal_reach_pct: 13.82
  - learner: esfq-ridge
    delay: 2
    episode: 15
    seeds: 10
    mean_goal_reach_pct: 10.60
    std_goal_reach_pct: 17.13
  - learner: esfq-ridge
    delay: 2
    episode: 16
    seeds: 10
    mean_goal_reach_pct: 10.30
    std_goal_reach_pct: 16.25
  - learner: esfq-ridge
    delay: 2
    episode: 17
    seeds: 10
    mean_goal_reach_pct: 10.50
    std_goal_reach_pct: 15.39
  - learner: esfq-ridge
    delay: 2
    episode: 18
    seeds: 10
    mean_goal_reach_pct: 11.30
    std_goal_reach_pct: 14.93
  - learner: esfq-ridge
    delay: 2
    episode: 19
    seeds: 10
    mean_goal_reach_pct: 14.40
    std_goal_reach_pct: 19.59
  - learner: esfq-ridge
    delay: 2
    episode: 20
    seeds: 10
    mean_goal_reach_pct: 14.20
    std_goal_reach_pct: 18.94
  - learner: esfq-ridge
    delay: 2
    episode: 21
    seeds: 10
    mean_goal_reach_pct: 11.30
    std_goal_reach_pct: 14.52
  - learner: esfq-ridge
    delay: 2
    episode: 22
    seeds: 10
    mean_goal_reach_pct: 10.70
    std_goal_reach_pct: 13.36
  - learner: esfq-ridge
    delay: 2
    episode: 23
    seeds: 10
    mean_goal_reach_pct: 12.10
    std_goal_reach_pct: 16.04
  - learner: esfq-ridge
    delay: 2
    episode: 24
    seeds: 10
    mean_goal_reach_pct: 14.40
    std_goal_reach_pct: 20.97
  - learner: esfq-ridge
    delay: 2
    episode: 25
    seeds: 10
    mean_goal_reach_pct: 18.80
    std_goal_reach_pct: 24.19
  - learner: esfq-ridge
    delay: 2
    episode: 26
    seeds: 10
    mean_goal_reach_pct: 23.00
    std_goal_reach_pct: 24.35
  - learner: esfq-ridge
    delay: 2
    episode: 27
    seeds: 10
    mean_goal_reach_pct: 25.80
    std_goal_reach_pct: 28.48
  - learner: esfq-ridge
    delay: 2
    episode: 28
    seeds: 10
    mean_goal_reach_pct: 23.50
    std_goal_reach_pct: 30.79
  - learner: esfq-ridge
    delay: 2
    episode: 29
    seeds: 10
    mean_goal_reach_pct: 26.80
    std_goal_reach_pct: 32.55
  - learner: esfq-ridge
    delay: 2
    episode: 30
    seeds: 10
    mean_goal_reach_pct: 27.20
    std_goal_reach_pct: 32.43
  - learner: esfq-ridge
    delay: 2
    episode: 31
    seeds: 10
    mean_goal_reach_pct: 25.90
    std_goal_reach_pct: 32.77
  - learner: esfq-ridge
    delay: 2
    episode: 32
    seeds: 10
    mean_goal_reach_pct: 17.40
    std_goal_reach_pct: 26.94
  - learner: esfq-ridge
    delay: 2
    episode: 33
    seeds: 10
    mean_goal_reach_pct: 20.50
    std_goal_reach_pct: 27.89
  - learner: esfq-ridge
    delay: 2
    episode: 34
    seeds: 10
    mean_goal_reach_pct: 21.60
    std_goal_reach_pct: 25.91
  - learner: esfq-ridge
    delay: 2
    episode: 35
    seeds: 10
    mean_goal_reach_pct: 22.10
    std_goal_reach_pct: 27.44
  - learner: esfq-ridge
    delay: 2
    episode: 36
    seeds: 10
    mean_goal_reach_pct: 22.30
    std_goal_reach_pct: 28.58
  - learner: esfq-ridge
    delay: 2
    episode: 37
    seeds: 10
    mean_goal_reach_pct: 23.30
    std_goal_reach_pct: 31.04
  - learner: esfq-ridge
    delay: 2
    episode: 38
    seeds: 10
    mean_goal_reach_pct: 25.20
    std_goal_reach_pct: 33.18
  - learner: esfq-ridge
    delay: 2
    episode: 39
    seeds: 10
    mean_goal_reach_pct: 25.80
    std_goal_reach_pct: 32.69
  - learner: esfq-ridge
    delay: 2
    episode: 40
    seeds: 10
    mean_goal_reach_pct: 30.80
    std_goal_reach_pct: 32.87
  - learner: esfq-ridge
    delay: 2
    episode: 41
    seeds: 10
    mean_goal_reach_pct: 29.80
    std_goal_reach_pct: 30.73
  - learner: esfq-ridge
    delay: 2
    episode: 42
    seeds: 10
    mean_goal_reach_pct: 28.70
    std_goal_reach_pct: 29.81
  - learner: esfq-ridge
    delay: 2
    episode: 43
    seeds: 10
    mean_goal_reach_pct: 25.30
    std_goal_reach_pct: 27.40
  - learner: esfq-ridge
    delay: 2
    episode: 44
    seeds: 10
    mean_goal_reach_pct: 22.70
    std_goal_reach_pct: 27.78
  - learner: esfq-ridge
    delay: 2
    episode: 45
    seeds: 10
    mean_goal_reach_pct: 21.20
    std_goal_reach_pct: 27.12
  - learner: esfq-ridge
    delay: 2
    episode: 46
    seeds: 10
    mean_goal_reach_pct: 22.60
    std_goal_reach_pct: 27.46
  - learner: esfq-ridge
    delay: 2
    episode: 47
    seeds: 10
    mean_goal_reach_pct: 24.70
    std_goal_reach_pct: 28.30
  - learner: esfq-ridge
    delay: 2
    episode: 48
    seeds: 10
    mean_goal_reach_pct: 25.00
    std_goal_reach_pct: 28.56
  - learner: esfq-ridge
    delay: 2
    episode: 49
    seeds: 10
    mean_goal_reach_pct: 24.40
    std_goal_reach_pct: 28.18
  - learner: esfq-ridge
    delay: 2
    episode: 50
    seeds: 10
    mean_goal_reach_pct: 25.30
    std_goal_reach_pct: 29.71
episodes_to_80:
  - learner: esfq-ridge
    delay: 2
    seeds: 10
    seeds_reached: 2
    mean_first_episode_80: 14.50
