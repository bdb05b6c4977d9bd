# A coerce data set on Kubernetes: an Indexed Job, one pod per shard (JOB_COMPLETION_INDEX is
# the shard), each generating on its own emptyDir and copying the finished shard into the
# shared volume; then the merge Job below.
#   kubectl apply -f tools/cluster/k8s/data-job.yaml
#   kubectl wait --for=condition=complete job/coerce-data --timeout=6h
#   kubectl apply -f tools/cluster/k8s/merge-job.yaml
# Set the image, SHARDS (= completions), the spec in args, and the claim of the shared volume.
apiVersion: batch/v1
kind: Job
metadata:
  name: coerce-data
spec:
  completionMode: Indexed
  completions: 16
  parallelism: 16
  backoffLimitPerIndex: 3
  maxFailedIndexes: 0
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: shard
          image: REGISTRY/coerce:latest
          command: ["/usr/local/bin/coerce-shard"]
          args: ["--preset", "paper", "--seed", "0"]
          env:
            - name: SHARDS
              value: "16"
          resources:
            requests:
              cpu: "8"
              memory: 8Gi
          volumeMounts:
            - name: work
              mountPath: /work
            - name: out
              mountPath: /out
      volumes:
        - name: work
          emptyDir: {}
        - name: out
          persistentVolumeClaim:
            claimName: coerce-data
