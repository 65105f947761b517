# fig5.10 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.10
profile: default
episodes_to_80:
  - learner: esfq
    delay: 1
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 3
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 5
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 10
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 20
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq
    delay: 27
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 1
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 3
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 5
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 10
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 20
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 27
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 1
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 3
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 5
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 10
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 20
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-searched
    delay: 27
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 1
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 3
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 5
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 10
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 20
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: esfq-washout-1
    delay: 27
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 1
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 3
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 5
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 10
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 20
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-augmented
    delay: 27
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 1
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 3
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 5
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 10
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 20
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
  - learner: nfq-delay-line
    delay: 27
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
    min_first_episode_80: null
    max_first_episode_80: null
