# A workspace sweep as a Kubernetes Indexed Job (docs/cluster.md): `completions` pods, each
# running one shard (fold-plan reads JOB_COMPLETION_INDEX, which Kubernetes sets, and
# FOLD_PLAN_SHARDS, which must equal `completions`, with --shard auto) and writing its CSV
# to a shared volume; `fold-plan sweep merge` then joins them. Tested by tests/cluster.rs,
# which runs the container command with the variables Kubernetes sets.
apiVersion: batch/v1
kind: Job
metadata:
  name: fold-plan-sweep
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sweep
          # An image with fold-plan on its PATH and this repository's robots/ and
          # problems/ in its working directory.
          image: fold-plan:latest
          env:
            - name: FOLD_PLAN_SHARDS
              value: "8"
          command: ["sh", "-c"]
          args:
            - >-
              fold-plan sweep --robot robots/clopema.urdf --problem problems/towel.toml
              --x-f -1.0:1.0:0.05 --cases 0,1,2,3 --jobs 2 --shard auto --quiet
              --out /shards/sweep-$JOB_COMPLETION_INDEX.csv
          resources:
            requests:
              cpu: "2"
          volumeMounts:
            - name: shards
              mountPath: /shards
      volumes:
        - name: shards
          persistentVolumeClaim:
            claimName: fold-plan-shards
