# Each cloud service is a stateless Deployment behind a Service; PostgreSQL is external (managed or replicated),
# its URL in the Secret `vantage-db` (key `url`). The service token (role `service`: the mission service calling
# registration, nbv and thermal-model) is the Secret `vantage-service-token` (key `token`), mounted as a file:
#   openssl rand -hex 32 > token && kubectl create secret generic vantage-service-token --from-file=token && rm token
# The probes are gRPC health checks, which stay anonymous; they speak plaintext, so TLS (--tls-cert-file,
# --tls-key-file) needs exec probes or a mesh in front.
apiVersion: apps/v1
kind: Deployment
metadata: {name: vantage-registration}
spec:
  replicas: 2
  selector: {matchLabels: {app: vantage-registration}}
  template:
    metadata: {labels: {app: vantage-registration}}
    spec:
      containers:
        - name: registration
          image: vantage:latest
          args: ["vantage-registration", "--listen", "0.0.0.0:50061"]
          env:
            - name: VANTAGE_SERVICE_TOKEN_FILE
              value: /etc/vantage/service-token/token
          volumeMounts: [{name: service-token, mountPath: /etc/vantage/service-token, readOnly: true}]
          ports: [{containerPort: 50061}]
          readinessProbe: {grpc: {port: 50061}}
          livenessProbe: {grpc: {port: 50061}}
          resources: {requests: {cpu: "2", memory: 4Gi}}
      volumes: [{name: service-token, secret: {secretName: vantage-service-token, defaultMode: 0400}}]
---
apiVersion: v1
kind: Service
metadata: {name: vantage-registration}
spec:
  selector: {app: vantage-registration}
  ports: [{port: 50061, targetPort: 50061}]
---
apiVersion: apps/v1
kind: Deployment
metadata: {name: vantage-nbv}
spec:
  replicas: 2
  selector: {matchLabels: {app: vantage-nbv}}
  template:
    metadata: {labels: {app: vantage-nbv}}
    spec:
      containers:
        - name: nbv
          image: vantage:latest
          args: ["vantage-nbv", "--listen", "0.0.0.0:50062"]
          env:
            - name: VANTAGE_SERVICE_TOKEN_FILE
              value: /etc/vantage/service-token/token
          volumeMounts: [{name: service-token, mountPath: /etc/vantage/service-token, readOnly: true}]
          ports: [{containerPort: 50062}]
          readinessProbe: {grpc: {port: 50062}}
          livenessProbe: {grpc: {port: 50062}}
          resources: {requests: {cpu: "2", memory: 4Gi}}
      volumes: [{name: service-token, secret: {secretName: vantage-service-token, defaultMode: 0400}}]
---
apiVersion: v1
kind: Service
metadata: {name: vantage-nbv}
spec:
  selector: {app: vantage-nbv}
  ports: [{port: 50062, targetPort: 50062}]
---
apiVersion: apps/v1
kind: Deployment
metadata: {name: vantage-thermal-model}
spec:
  replicas: 2
  selector: {matchLabels: {app: vantage-thermal-model}}
  template:
    metadata: {labels: {app: vantage-thermal-model}}
    spec:
      containers:
        - name: thermal-model
          image: vantage:latest
          args: ["vantage-thermal-model", "--listen", "0.0.0.0:50063"]
          env:
            - name: VANTAGE_SERVICE_TOKEN_FILE
              value: /etc/vantage/service-token/token
          volumeMounts: [{name: service-token, mountPath: /etc/vantage/service-token, readOnly: true}]
          ports: [{containerPort: 50063}]
          readinessProbe: {grpc: {port: 50063}}
          livenessProbe: {grpc: {port: 50063}}
          resources: {requests: {cpu: "1", memory: 2Gi}}
      volumes: [{name: service-token, secret: {secretName: vantage-service-token, defaultMode: 0400}}]
---
apiVersion: v1
kind: Service
metadata: {name: vantage-thermal-model}
spec:
  selector: {app: vantage-thermal-model}
  ports: [{port: 50063, targetPort: 50063}]
---
apiVersion: apps/v1
kind: Deployment
metadata: {name: vantage-mission}
spec:
  replicas: 2
  selector: {matchLabels: {app: vantage-mission}}
  template:
    metadata: {labels: {app: vantage-mission}}
    spec:
      containers:
        - name: mission
          image: vantage:latest
          args: ["vantage-mission", "--listen", "0.0.0.0:50060", "--registration", "vantage-registration:50061",
                 "--planner", "vantage-nbv:50062", "--thermal-model", "vantage-thermal-model:50063"]
          env:
            - name: VANTAGE_DATABASE_URL
              valueFrom: {secretKeyRef: {name: vantage-db, key: url}}
            # The bootstrap admin token (README "Tokens"): make the others with vantage-ctl token create, then it may go.
            - name: VANTAGE_ADMIN_TOKEN
              valueFrom: {secretKeyRef: {name: vantage-admin-token, key: token, optional: true}}
            - name: VANTAGE_SERVICE_TOKEN_FILE
              value: /etc/vantage/service-token/token
          volumeMounts: [{name: service-token, mountPath: /etc/vantage/service-token, readOnly: true}]
          ports: [{containerPort: 50060}]
          readinessProbe: {grpc: {port: 50060}}
          livenessProbe: {grpc: {port: 50060}}
      volumes: [{name: service-token, secret: {secretName: vantage-service-token, defaultMode: 0400}}]
---
apiVersion: v1
kind: Service
metadata: {name: vantage-mission}
spec:
  selector: {app: vantage-mission}
  ports: [{port: 50060, targetPort: 50060}]
