# The results campaign (docs/gpu.md, "The results campaign"). `specloco campaign next` takes the
# first GPU job below whose ledger entry results/<setting>/<method>/<seed>/ is not there yet and whose
# needs hold (`--device cpu`: the first such CPU job); `specloco campaign status` lists them;
# `specloco campaign report` writes the README's Results section from the ledger, the CPU entries in
# tables of their own. A job's `device` (gpu, the default, or cpu) says where it trains, its
# `protocol` (scratch, the default, or finetune; src/specloco/campaign/protocol.py) how.
campaign:
  preset: paper            # the paper code's PPO settings (8192 envs, batches of 245 760 env steps)
  # Env-step budget of a job (the curriculum is spread over it). The paper trained 400 M; a job sized
  # to wall_limit below (install and evaluation included) reaches far less. First guess, to be set from
  # the first job's campaign.json `suggested.steps` (measured steps/s x training time).
  steps: 20000000
  eval_every: 2457600      # 10 PPO batches: the granularity at which the time budget stops training
  time_budget: 240         # s of training per job, compilation included (campaign.json suggests the next)
  wall_limit: 600          # s one whole job may take (e.g. a batch job's --time); `suggested` fills it
  rollouts: 20             # the paper's protocol: 9 speeds (specloco.eval PAPER_SPEEDS) x 20 x 500 steps
  eval_steps: 500
  # CPU jobs evaluate with the same protocol. A `cpu:` block here (or in one job) may set rollouts,
  # eval_steps and time_budget for CPU jobs only. The full protocol was measured on the 2-core CPU
  # machine of this project (2026-12-24, the bundled distilled MG policy, jax on the CPU): 81 s wall
  # (90 s CPU) for one policy with a warm compilation cache, 141 s wall (99 s CPU) with a cold one and
  # the machine loaded by other jobs, so CPU jobs keep all 20 rollouts.

gates:
  # Each verdict is read from the raw output it names (src/specloco/campaign/gates.py): every reward
  # listed keeps at least min_survival of its rollouts alive at every measured speed. `specloco
  # campaign status` prints each verdict with the file's commit and figures.
  stl-learnability-mg:
    measured: results/bench/learnability-finetune-mg.json
    rewards: ["stl:human-mg-fitted", "stl:paper-gpt55-mg-fitted"]
    min_survival: 0.9
  stl-learnability-ga:
    # from scratch (measured before a GA distilled policy was bundled): 5 x 10^5 steps, both stand and survive
    measured: results/bench/learnability-scratch-ga.json
    rewards: ["stl:human-ga-fitted", "stl:paper-gpt55-ga-fitted"]
    min_survival: 0.9
  stl-learnability-qwen-mg:
    measured: results/bench/learnability-finetune-mg.json
    rewards: ["stl:paper-qwen36-mg-fitted"]
    min_survival: 0.9

jobs:
  # Table II of the paper (MG, gait-aware)
  - {setting: mg, method: heuristic, seed: 0, reward: heuristic, label: Heuristic}
  - {setting: mg, method: human, seed: 0, reward: "stl:human-mg-fitted", label: Human-MG,
     needs: ["gate:stl-learnability-mg"]}
  - {setting: mg, method: gpt55, seed: 0, reward: "stl:paper-gpt55-mg-fitted", label: GPT-MG,
     needs: ["gate:stl-learnability-mg"]}
  # Table I of the paper (GA, gait-agnostic)
  - {setting: ga, method: heuristic, seed: 0, reward: heuristic, label: Heuristic}
  - {setting: ga, method: human, seed: 0, reward: "stl:human-ga-fitted", label: Human-GA,
     needs: ["gate:stl-learnability-ga"]}
  - {setting: ga, method: gpt55, seed: 0, reward: "stl:paper-gpt55-ga-fitted", label: GPT-GA,
     needs: ["gate:stl-learnability-ga"]}
  # Text2Reward: LLM-generated code (`specloco generate-reward`) saved at these paths; the bundled
  # hand-written examples are not Text2Reward output and are not trained here.
  - {setting: mg, method: t2r, seed: 0, reward: "code:results/inputs/t2r-mg.py", label: T2R-MG,
     needs: ["file:results/inputs/t2r-mg.py"]}
  - {setting: ga, method: t2r, seed: 0, reward: "code:results/inputs/t2r-ga.py", label: T2R-GA,
     needs: ["file:results/inputs/t2r-ga.py"]}
  - {setting: mg, method: qwen, seed: 0, reward: "stl:paper-qwen36-mg-fitted", label: Qwen-MG,
     needs: ["gate:stl-learnability-qwen-mg"]}
  - {setting: ga, method: qwen, seed: 0, reward: "stl:paper-qwen36-ga-fitted", label: Qwen-GA,
     needs: ["file:src/specloco/specs/paper-qwen36-ga-fitted.yaml", "gate:stl-learnability-ga"]}
  # The robustness horizon H (the paper's Table IV, MG, ablates GPT-MG and Qwen-MG; Table III is GA);
  # here Human-MG, whose H = 10 (the spec set's own) is the main job
  - {setting: mg, method: human-h1, seed: 0, reward: "stl:human-mg-fitted", horizon: 1, label: Human-MG,
     group: ablation, needs: ["gate:stl-learnability-mg"]}
  - {setting: mg, method: human-h5, seed: 0, reward: "stl:human-mg-fitted", horizon: 5, label: Human-MG,
     group: ablation, needs: ["gate:stl-learnability-mg"]}
  - {setting: mg, method: human-h20, seed: 0, reward: "stl:human-mg-fitted", horizon: 20, label: Human-MG,
     group: ablation, needs: ["gate:stl-learnability-mg"]}
  - {setting: mg, method: human-h30, seed: 0, reward: "stl:human-mg-fitted", horizon: 30, label: Human-MG,
     group: ablation, needs: ["gate:stl-learnability-mg"]}
  # CPU jobs: the MG table (the paper's Table II) fine-tuned from the bundled distilled MG policy
  # (protocol finetune: smoke preset, FINE_TUNE_OVERRIDES and FINE_TUNE_CPU_BATCH, i.e. lr 3e-5, no speed
  # curriculum, observation statistics kept, exploration std 0.1, 128 envs x batch 128),
  # 100 000 env steps each, three seeds, on a CPU (`specloco campaign next --device cpu`). Their
  # method is the GPU job's with `-ft` (fine-tuned), so their entries results/mg/<method>-ft/<seed>/
  # never meet the GPU jobs' results/mg/<method>/0/; the report shows them in CPU tables of their own.
  - {setting: mg, method: heuristic-ft, seed: 0, reward: heuristic, label: Heuristic, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: mg, method: heuristic-ft, seed: 1, reward: heuristic, label: Heuristic, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: mg, method: heuristic-ft, seed: 2, reward: heuristic, label: Heuristic, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: mg, method: human-ft, seed: 0, reward: "stl:human-mg-fitted", label: Human-MG, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: mg, method: human-ft, seed: 1, reward: "stl:human-mg-fitted", label: Human-MG, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: mg, method: human-ft, seed: 2, reward: "stl:human-mg-fitted", label: Human-MG, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: mg, method: gpt55-ft, seed: 0, reward: "stl:paper-gpt55-mg-fitted", label: GPT-MG, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: mg, method: gpt55-ft, seed: 1, reward: "stl:paper-gpt55-mg-fitted", label: GPT-MG, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: mg, method: gpt55-ft, seed: 2, reward: "stl:paper-gpt55-mg-fitted", label: GPT-MG, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: mg, method: qwen-ft, seed: 0, reward: "stl:paper-qwen36-mg-fitted", label: Qwen-MG, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: mg, method: qwen-ft, seed: 1, reward: "stl:paper-qwen36-mg-fitted", label: Qwen-MG, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: mg, method: qwen-ft, seed: 2, reward: "stl:paper-qwen36-mg-fitted", label: Qwen-MG, device: cpu,
     protocol: finetune, steps: 100000}
  # The Text2Reward baseline's CPU rows use the hand-written example reward (not produced by a language
  # model; its label says so) until a generated results/inputs/t2r-mg.py is given
  - {setting: mg, method: t2r-example-ft, seed: 0, reward: "code:src/specloco/rewards/examples/t2r_example_mg.py",
     label: T2R-MG (hand-written stand-in), device: cpu, protocol: finetune, steps: 100000}
  - {setting: mg, method: t2r-example-ft, seed: 1, reward: "code:src/specloco/rewards/examples/t2r_example_mg.py",
     label: T2R-MG (hand-written stand-in), device: cpu, protocol: finetune, steps: 100000}
  - {setting: mg, method: t2r-example-ft, seed: 2, reward: "code:src/specloco/rewards/examples/t2r_example_mg.py",
     label: T2R-MG (hand-written stand-in), device: cpu, protocol: finetune, steps: 100000}
  # The GA table (the paper's Table I) the same way, fine-tuned from the bundled distilled GA policy;
  # seed by seed, so that each seed covers every reward before the next starts
  - {setting: ga, method: heuristic-ft, seed: 0, reward: "heuristic", label: Heuristic, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: human-ft, seed: 0, reward: "stl:human-ga-fitted", label: Human-GA, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: gpt55-ft, seed: 0, reward: "stl:paper-gpt55-ga-fitted", label: GPT-GA, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: qwen-ft, seed: 0, reward: "stl:paper-qwen36-ga-fitted", label: Qwen-GA, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: t2r-example-ft, seed: 0, reward: "code:src/specloco/rewards/examples/t2r_example_ga.py", label: T2R-GA (hand-written stand-in), device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: heuristic-ft, seed: 1, reward: "heuristic", label: Heuristic, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: human-ft, seed: 1, reward: "stl:human-ga-fitted", label: Human-GA, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: gpt55-ft, seed: 1, reward: "stl:paper-gpt55-ga-fitted", label: GPT-GA, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: qwen-ft, seed: 1, reward: "stl:paper-qwen36-ga-fitted", label: Qwen-GA, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: t2r-example-ft, seed: 1, reward: "code:src/specloco/rewards/examples/t2r_example_ga.py", label: T2R-GA (hand-written stand-in), device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: heuristic-ft, seed: 2, reward: "heuristic", label: Heuristic, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: human-ft, seed: 2, reward: "stl:human-ga-fitted", label: Human-GA, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: gpt55-ft, seed: 2, reward: "stl:paper-gpt55-ga-fitted", label: GPT-GA, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: qwen-ft, seed: 2, reward: "stl:paper-qwen36-ga-fitted", label: Qwen-GA, device: cpu,
     protocol: finetune, steps: 100000}
  - {setting: ga, method: t2r-example-ft, seed: 2, reward: "code:src/specloco/rewards/examples/t2r_example_ga.py", label: T2R-GA (hand-written stand-in), device: cpu,
     protocol: finetune, steps: 100000}
