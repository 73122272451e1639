(define (problem p3) (:domain door)
  (:objects a b - room)
  (:init (at a) (closed))
  (:goal (and (at b) (alarm))))
