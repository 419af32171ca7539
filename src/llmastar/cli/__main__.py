from llmastar.cli import main

main()
