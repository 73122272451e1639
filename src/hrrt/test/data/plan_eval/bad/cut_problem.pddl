(define (problem cut) (:domain door)
  (:objects a b - room)
  (:init (at a) (closed)
  (:goal (and (at b) (closed))))
