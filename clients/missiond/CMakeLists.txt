# lf-missiond, the lifelong mission daemon (built in the clients issue).
