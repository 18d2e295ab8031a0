# Branches isolated: discrete and continuous tokens never attend to each other (the method).
branch_comm: false
