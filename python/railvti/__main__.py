from railvti.cli import main

raise SystemExit(main())
