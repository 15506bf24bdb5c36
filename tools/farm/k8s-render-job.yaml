# A Kubernetes Indexed Job: each pod renders one part of the playback steps into one shared volume.
# kubectl apply -f k8s-render-job.yaml ; the image must hold Keyframer (tools/setup.sh + tools/build.sh) and a
# Vulkan driver (lavapipe works on any node; a GPU node with its driver works too).
apiVersion: batch/v1
kind: Job
metadata:
  name: keyframer-render
spec:
  completionMode: Indexed
  completions: 8          # the number of parts: keep equal to PARTS below
  parallelism: 8
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: render
          image: keyframer:latest
          command: ["/opt/keyframer/tools/farm/render-part.sh"]
          args: ["$(JOB_COMPLETION_INDEX)", "$(PARTS)", "/work/animation.json", "/frames", "--size", "1280x720"]
          env:
            - name: PARTS
              value: "8"
            - name: KEYFRAMER_RENDER
              value: /opt/keyframer/build/release/keyframer-render
            - name: VK_DRIVER_FILES   # lavapipe; drop this on GPU nodes
              value: /usr/share/vulkan/icd.d/lvp_icd.x86_64.json
          volumeMounts:
            - {name: frames, mountPath: /frames}
            - {name: work, mountPath: /work, readOnly: true}
      volumes:
        - name: frames
          persistentVolumeClaim: {claimName: keyframer-frames}   # ReadWriteMany: every pod writes here
        - name: work
          configMap: {name: keyframer-animation}                # holds animation.json
