def main(args=None):
    raise SystemExit("not built yet")
