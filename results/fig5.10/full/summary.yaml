# fig5.10 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.10
profile: full
episodes_to_80:
  - learner: esfq
    delay: 0
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 0
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 0
    seeds: 10
    seeds_reached: 1
    mean_first_episode_80: 89.00
    min_first_episode_80: 89
    max_first_episode_80: 89
  - learner: esfq-extended
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 0
    seeds: 10
    seeds_reached: 1
    mean_first_episode_80: 110.00
    min_first_episode_80: 110
    max_first_episode_80: 110
  - learner: esfq-extended-action-feedback
    delay: 1
    seeds: 10
    seeds_reached: 1
    mean_first_episode_80: 96.00
    min_first_episode_80: 96
    max_first_episode_80: 96
  - learner: esfq-extended-action-feedback
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 0
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 0
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 0
    seeds: 10
    seeds_reached: 2
    mean_first_episode_80: 97.00
    min_first_episode_80: 92
    max_first_episode_80: 102
  - learner: nfq-augmented
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 0
    seeds: 10
    seeds_reached: 3
    mean_first_episode_80: 69.67
    min_first_episode_80: 58
    max_first_episode_80: 80
  - learner: nfq-delay-line
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 0
    seeds: 10
    seeds_reached: 1
    mean_first_episode_80: 117.00
    min_first_episode_80: 117
    max_first_episode_80: 117
  - learner: nfq-memoryless
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-memoryless
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
