# The merge step after tools/cluster/k8s/data-job.yaml: gathers /out/shards-in/* into /out.
apiVersion: batch/v1
kind: Job
metadata:
  name: coerce-data-merge
spec:
  backoffLimit: 2
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: merge
          image: REGISTRY/coerce:latest
          command: ["/bin/sh", "-c"]
          args: ["coerce data merge --out /out /out/shards-in/[0-9]*"]
          volumeMounts:
            - name: out
              mountPath: /out
      volumes:
        - name: out
          persistentVolumeClaim:
            claimName: coerce-data
