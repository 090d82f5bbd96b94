# The merge step of bench/k8s/nightly-indexed-job.yaml: apply once the shards Job is
# complete (kubectl wait --for=condition=complete job/coopsim-nightly). It joins the
# shard stores of NIGHT into the persistent store /bench/bench.sqlite, where the merged
# night is compared with the previous one; exit 1 (the Job fails) on a regression.
apiVersion: batch/v1
kind: Job
metadata:
  name: coopsim-nightly-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: coopsim:latest
          workingDir: /opt/coopsim
          env:
            - {name: NIGHT, value: "nightly"}
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec build/release/bin/coopsim bench merge /bench/bench.sqlite
              /bench/shards/$NIGHT/shard*.sqlite --out-report /bench/report/$NIGHT
          volumeMounts: [{name: bench, mountPath: /bench}]
      volumes:
        - name: bench
          persistentVolumeClaim: {claimName: coopsim-bench}
