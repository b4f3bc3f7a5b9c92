# Filter plugins: each folder holds a static algorithm target and a MODULE entry point.
