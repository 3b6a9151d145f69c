"""``python -m wheelrail``: the command-line interface."""

if __name__ == "__main__":
    from wheelrail.cli import main

    main()
