# Which a2c shape learns AD-VAT 2D fastest per env step? The batched-learner issue asks a2c
# to reach validation AR 300 within 1.5x A3C's env steps (A3C, configs/learners_2d.yaml seeds
# 1-3: 275k-396k env steps to 300). a2c with 128 episodes per Adam step needed 5-13x: each
# step averages 128 episodes' gradients, so per env step it takes 128x fewer Adam steps than
# one A3C worker. The arms trade batch width (B = num_envs) against steps per env step:
# fewer episodes per step, several PPO epochs per rollout, a larger learning rate. Every arm
# trains ~1.0M env steps (global_updates x B x 20) and validates every ~41k env steps with
# 100 episodes against Nav on block maps, as learners_2d.yaml does; compare steps_to_250 and
# steps_to_300 in trials.csv.
#   advat experiment configs/a2c_shapes_2d.yaml --jobs 2 --workers 1 --out runs/a2c_shapes
description: a2c batch width, PPO epochs and learning rate, AD-VAT 2D, learning per env step
seeds: 1
runs:
  B128: {config: advat_2d_a2c.yaml, overrides: [learner.global_updates=400, validation.every=16]}
  B32: {config: advat_2d_a2c.yaml,
        overrides: [learner.num_envs=32, learner.global_updates=1600, validation.every=64]}
  B16: {config: advat_2d_a2c.yaml,
        overrides: [learner.num_envs=16, learner.global_updates=3200, validation.every=128]}
  B64-ppo4: {config: advat_2d_a2c.yaml,
             overrides: [learner.num_envs=64, learner.algorithm=ppo, learner.ppo_epochs=4,
                         learner.global_updates=800, validation.every=32]}
  B32-ppo4: {config: advat_2d_a2c.yaml,
             overrides: [learner.num_envs=32, learner.algorithm=ppo, learner.ppo_epochs=4,
                         learner.global_updates=1600, validation.every=64]}
  B128-lr3e-3: {config: advat_2d_a2c.yaml,
                overrides: [tracker.lr=0.003, target.lr=0.003, learner.global_updates=400,
                            validation.every=16]}
  B16-ppo4: {config: advat_2d_a2c.yaml,
             overrides: [learner.num_envs=16, learner.algorithm=ppo, learner.ppo_epochs=4,
                         learner.global_updates=3200, validation.every=128]}
  # Adam's epsilon (the reference's 1e-3) is large next to the RMS of a gradient averaged
  # over B episodes, so it shrinks each step toward plain SGD: the same arms with 1e-5.
  B128-eps1e-5: {config: advat_2d_a2c.yaml,
                 overrides: [learner.adam_eps=0.00001, learner.global_updates=400,
                             validation.every=16]}
  B32-eps1e-5: {config: advat_2d_a2c.yaml,
                overrides: [learner.num_envs=32, learner.adam_eps=0.00001,
                            learner.global_updates=1600, validation.every=64]}
  B32-lr3e-3: {config: advat_2d_a2c.yaml,
               overrides: [learner.num_envs=32, tracker.lr=0.003, target.lr=0.003,
                           learner.global_updates=1600, validation.every=64]}
  # PPO minibatches (learner.ppo_minibatches = M): B = 128 keeps the batch's speed while a
  # rollout takes 4 x M Adam steps (M = 4: 6.25 per 1k env steps, as B32-ppo4; M = 16: 25).
  B128-ppo4-M4: {config: advat_2d_a2c.yaml,
                 overrides: [learner.algorithm=ppo, learner.ppo_epochs=4,
                             learner.ppo_minibatches=4, learner.global_updates=400,
                             validation.every=16]}
  B128-ppo4-M8: {config: advat_2d_a2c.yaml,
                 overrides: [learner.algorithm=ppo, learner.ppo_epochs=4,
                             learner.ppo_minibatches=8, learner.global_updates=400,
                             validation.every=16]}
  B128-ppo4-M16: {config: advat_2d_a2c.yaml,
                  overrides: [learner.algorithm=ppo, learner.ppo_epochs=4,
                              learner.ppo_minibatches=16, learner.global_updates=400,
                              validation.every=16]}
evaluate:
  episodes: 50
  settings:
    - {map: Block, target: Nav, scenario: ../scenarios/grid_block_nav.yaml}
