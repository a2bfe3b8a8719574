"""The results campaign: a plan of training jobs, a results ledger, one job per policy (on a GPU, or
for the plan's CPU jobs on a CPU).

* :mod:`specloco.campaign.plan` — ``results/plan.yaml``: the ordered jobs, their gates, the next job;
* :mod:`specloco.campaign.protocol` — what a job's ``device`` and ``protocol`` (``scratch``,
  ``finetune``) mean;
* :mod:`specloco.campaign.ledger` — ``results/<setting>/<method>/<seed>/``: whole entries, packed as
  one file each to be copied from the GPU machine and unpacked into the repository's ledger;
* :mod:`specloco.campaign.run` — ``specloco campaign next``: train (``--time-budget``) + evaluate +
  record one job; ``--rehearse`` runs a GPU job on the CPU; ``--device cpu`` the CPU jobs, resumably;
* :mod:`specloco.campaign.report` — the README's Results section from the ledger;
* :mod:`specloco.campaign.wheelhouse` — ``make wheelhouse``: the wheels for the offline install.

``scripts/gpu_run.sh OUTDIR`` runs one job on a GPU machine (docs/gpu.md, "The results campaign").
Importing this package loads no JAX.
"""
