# Kubernetes Indexed Job for a large `dz sim part1` campaign (docs/sim-output.md, section
# "Kubernetes"). Each pod runs shard JOB_COMPLETION_INDEX + 1 of SHARDS into the shared volume;
# merge afterwards with: dz sim merge /results/part1-shard-* --out /results/part1
# The image must contain the built dz binary (for example at /opt/dz/bin/dz).
apiVersion: batch/v1
kind: Job
metadata:
  name: dz-part1
spec:
  completionMode: Indexed
  completions: 100          # = SHARDS
  parallelism: 20
  backoffLimit: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: dz
          image: registry.example.com/dangerzone:latest
          env:
            - {name: RUNS, value: "1000000"}
            - {name: SHARDS, value: "100"}
            - {name: SEED, value: "1"}
          command: ["/bin/sh", "-c"]
          args:
            - >-
              i=$((JOB_COMPLETION_INDEX + 1));
              dz sim part1 --runs "$RUNS" --seed "$SEED" --shard "$i/$SHARDS" --jobs 4
              --no-plots --out "/results/part1-shard-$i"
          resources:
            requests: {cpu: "4", memory: 512Mi}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: dz-results}
