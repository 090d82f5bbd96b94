# The nightly benchmark matrix as a Kubernetes Indexed Job: each pod runs one shard
# (`coopsim bench` reads JOB_COMPLETION_INDEX, 0-based, and the shard count from
# COOPSIM_BENCH_SHARDS, kept equal to `completions`) into its own store on a shared
# volume; bench/k8s/nightly-merge-job.yaml then joins the shard stores into the
# persistent store and writes the night's report (exit 1 on a regression).
#   kubectl apply -f bench/k8s/nightly-indexed-job.yaml
#   kubectl wait --for=condition=complete job/coopsim-nightly --timeout=2h
#   kubectl apply -f bench/k8s/nightly-merge-job.yaml
# The image holds a coopsim build (scripts/install.sh) at /opt/coopsim; the volume
# claim `coopsim-bench` holds the stores (one file per shard: SQLite is not shared
# across nodes). Set NIGHT to a new value per night (e.g. the date), the same in both.
apiVersion: batch/v1
kind: Job
metadata:
  name: coopsim-nightly
spec:
  completionMode: Indexed
  completions: 3
  parallelism: 3
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: coopsim:latest
          workingDir: /opt/coopsim
          env:
            - {name: COOPSIM_BENCH_SHARDS, value: "3"}   # = completions
            - {name: NIGHT, value: "nightly"}
          command: ["/bin/sh", "-c"]
          args:
            - >-
              mkdir -p /bench/shards/$NIGHT &&
              exec build/release/bin/coopsim bench bench/nightly.yaml --jobs 2 --no-progress
              --store /bench/shards/$NIGHT/shard$JOB_COMPLETION_INDEX.sqlite
              --out /bench/shards/$NIGHT/out$JOB_COMPLETION_INDEX
          resources:
            requests: {cpu: "2", memory: 6Gi}
            limits: {cpu: "2", memory: 8Gi}
          volumeMounts: [{name: bench, mountPath: /bench}]
      volumes:
        - name: bench
          persistentVolumeClaim: {claimName: coopsim-bench}
