# The GPU results campaign (docs/gpu.md, "The results campaign"). `specloco campaign next` takes the
# first job below whose ledger entry results/<setting>/<method>/<seed>/ is not there yet and whose
# needs hold; `specloco campaign status` lists them; `specloco campaign report` writes the README's
# Results section from the ledger.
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

gates:
  stl-learnability-mg:
    holds: true
    evidence: >-
      benchmarks/learnability.py --setting mg, 2026-12-16 on the 2-core CPU (README, Benchmarks):
      eval episode length final/initial 1.166 (human-mg-fitted) and 1.282 (paper-gpt55-mg-fitted),
      >= 1; over the heuristic's final 1.730 and 1.902, >= 0.9.
  stl-learnability-ga:
    holds: true
    evidence: >-
      benchmarks/learnability.py --setting ga, 2026-12-16 on the 2-core CPU (loaded by other jobs):
      eval episode length 155.9 -> 199.3 (human-ga-fitted) and -> 200.0 (paper-gpt55-ga-fitted), the
      heuristic 155.9 -> 127.9; RESULT human_ga_fitted_end_over_start=1.279 human_ga_fitted_vs_heuristic=1.558
      paper_gpt55_ga_fitted_end_over_start=1.283 paper_gpt55_ga_fitted_vs_heuristic=1.563 (targets >= 1, >= 0.9).
  stl-learnability-qwen-mg:
    holds: true
    evidence: >-
      benchmarks/learnability.py --rewards heuristic,stl:paper-qwen36-mg-fitted, 2026-12-16 on the
      2-core CPU (loaded by other jobs): eval episode length 156.0 -> 200.0, the heuristic 156.0 -> 105.1;
      RESULT paper_qwen36_mg_fitted_end_over_start=1.282 paper_qwen36_mg_fitted_vs_heuristic=1.902.

jobs:
  # Tables I (MG)
  - {setting: mg, method: heuristic, seed: 0, reward: heuristic, label: Heuristic}
  - {setting: mg, method: human, seed: 0, reward: "stl:human-mg-fitted", label: Human-MG,
     needs: ["gate:stl-learnability-mg"]}
  - {setting: mg, method: gpt55, seed: 0, reward: "stl:paper-gpt55-mg-fitted", label: GPT-MG,
     needs: ["gate:stl-learnability-mg"]}
  # Table II (GA)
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
  # Tables III/IV: the robustness horizon H (Human-MG at the spec set's own H = 10 is the main job)
  - {setting: mg, method: human-h1, seed: 0, reward: "stl:human-mg-fitted", horizon: 1, label: Human-MG,
     group: ablation, needs: ["gate:stl-learnability-mg"]}
  - {setting: mg, method: human-h5, seed: 0, reward: "stl:human-mg-fitted", horizon: 5, label: Human-MG,
     group: ablation, needs: ["gate:stl-learnability-mg"]}
  - {setting: mg, method: human-h20, seed: 0, reward: "stl:human-mg-fitted", horizon: 20, label: Human-MG,
     group: ablation, needs: ["gate:stl-learnability-mg"]}
  - {setting: mg, method: human-h30, seed: 0, reward: "stl:human-mg-fitted", horizon: 30, label: Human-MG,
     group: ablation, needs: ["gate:stl-learnability-mg"]}
